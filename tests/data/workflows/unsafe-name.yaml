name: "x; touch INJECTED"
