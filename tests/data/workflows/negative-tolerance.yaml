name: bad
equilibrium:
  weight_tolerance: -1e-4
