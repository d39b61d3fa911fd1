# Large N (docs/fast-model.md, "Large N"): one grain-by-grain packing of N = 57600 discs on the
# fast model of `paper` (the same keys but the size, the layer 4 times as thick and as wide at
# the paper's aspect ratio), and its responses. Its deposition takes hours: prepare saves a
# checkpoint every 10 minutes, and make goes on from it after an interruption.
# Every key is documented in docs/parameters.md; keys left out take the paper's values.
name: paper-57600
seed: 2005
samples: 1
preparations: [grain-by-grain]
load_directions_deg: [0, 45]

grains:
  count: 57600
  r_min: 0.5
  r_max_over_r_min: 2.0      # radii uniform in [Rmin, 2 Rmin]
  density: 1.0               # m = density * pi R^2 (2D discs, I = m R^2 / 2)
  gravity: 1.0

box:
  layer_aspect_ratio: 4.0    # width : thickness of the layer, 4 : 1
  expected_solid_fraction: 0.82

contact:
  kappa: 1000.0              # k_n / P, P = total weight / box width
  kt_over_kn: 0.5
  mu: 0.5
  damping: critical-per-pair
  damping_ratio: 1.0

integrator:
  scheme: gear4              # third-order Gear predictor-corrector
  steps_per_contact_time: 50
  verlet_skin_over_r_min: 0.4

rain_like:
  grid_spacing_over_d_max: 1.25
  initial_speed: 0.1

grain_by_grain:
  steps_between_grains: 100
  integrator:                  # the deposition's own step (2 t_c between grains, as above)
    scheme: gear4
    steps_per_contact_time: 35
    steps_between_grains: 70
  hold:                        # buried grains held at rest, set free when their load changes
    depth_over_d_max: 4.0
    release_force_change: 1.0  # grain weights (2.0 moves nu_GG by 5 combined errors)

equilibrium:
  check_every_steps: 100
  weight_tolerance: 1.0e-4
  kinetic_energy_per_grain: 1.0e-8
  min_contacts_per_grain: 2
  max_steps: 20000000

overload:
  force_over_mean_weight: 0.5    # measured: F0 >= 1 weight changes contacts in many overloads (docs/response.md)
  ramp_steps: 10000
  load_points_per_sample: 32   # one sample: the profile's noise is that of its load points
  method: static-sliding
  dynamic_audit:
    load_points: 1             # per response: load point 0, the figure-7 one
  linearity_tolerance: 0.02

coarse_grain:
  window_over_mean_diameter: 7.5
  x_over_h_max: 3.0
  x_over_h_step: 0.05

elastic_fit:
  nu_min: 0.0
  nu_max: 0.49
  bootstrap_resamples: 200
