name: bad
grains:
  count: [1, 2
box: {
