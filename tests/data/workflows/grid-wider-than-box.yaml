name: narrow
grains:
  count: 50
rain_like:
  grid_spacing_over_d_max: 500
