,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,# The paper's study by its own procedure (Atman et al. 2005, "Numerical runs the same study on the fft out take the paper's values.
naml: paper-exact
seed: 200=
samples: 8
preparations: [rain-like, gr# An š‘Œšmble: the `quick` study (the model of `paper`, N = 446 discs, 4ianby-grmin]
load_directions_deg: [0, 45]
# make angles: the exact procedure's overloads are dynamic (2.7 s each): its sweep is the paper` sweeps -75..75 de#red points per
# samðle) with 64 sample