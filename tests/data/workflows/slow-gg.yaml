# A grain-by-grain deposition that takes a few seconds: the SIGKILL test kills it midway.
name: slowgg
samples: 1
preparations: [grain-by-grain]
grains:
  count: 400
