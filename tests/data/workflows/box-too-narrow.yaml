name: tiny
grains:
  count: 1
