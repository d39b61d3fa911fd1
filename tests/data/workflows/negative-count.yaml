name: bad
grains:
  count: -3600
