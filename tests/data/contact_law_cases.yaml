# Cases of the contact law (lib/dem/contact_law.cpp) with their expected outcome.
# Written by contact_law_cases.py from the stated physics; do not edit by hand.
# Force on j (i gets the opposite), torques on i and j, f_n after clipping, f_t
# along t = (-n_y, n_x), xi the spring after the evaluation.
cases:
  - name: "head_on_compression_damped"
    why: "closing along x, a new contact: spring plus dashpot push, no tangential part"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.7
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 2.0
      y: 1.0
      vx: 0.6
      vy: 0.1
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 2.98
      y: 1.0
      vx: -0.4
      vy: 0.1
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.0
    vt_previous: 0.0
    touching: false
    dt_inc: 0.001
    expected:
      touching: true
      fx: 47.74329108324209
      fy: 0.0
      torque_i: 0.0
      torque_j: 0.0
      f_n: 47.74329108324209
      f_t: 0.0
      xi: 0.0
      sliding: false
      vt_previous: 0.0
      delta: 0.020000000000000018
      c: 27.743291083242074
      v_n: -1.0
      v_t: 0.0
      clipped: false
      xi_advanced: 0.0
      f_t_trial: 0.0
      f_t_cap: 23.871645541621046
      scale:
        force: 47.74329108324209
        torque: 23.871645541621046
        spring: 0.047743291083242094
  - name: "head_on_opening_damped"
    why: "opening along a 3-4-5 line: the dashpot reduces the push, which stays > 0"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.7
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 1.0
      y: 1.0
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 1.5859375
      y: 1.78125
      vx: 0.03
      vy: 0.04
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.0
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 13.230201267502737
      fy: 17.640268356670315
      torque_i: 3.3881317890172014e-19
      torque_j: 3.3881317890172014e-19
      f_n: 22.050335445837895
      f_t: -6.938893903907229e-19
      xi: 1.3877787807814457e-21
      sliding: false
      vt_previous: 0.0
      delta: 0.0234375
      c: 27.743291083242074
      v_n: 0.05
      v_t: 1.3877787807814458e-18
      clipped: false
      xi_advanced: 1.3877787807814457e-21
      f_t_trial: -6.938893903907229e-19
      f_t_cap: 11.025167722918948
      scale:
        force: 23.4375
        torque: 11.71875
        spring: 0.0234375
  - name: "opening_clipped"
    why: "dashpot larger than the spring on unloading: total clipped to 0, cap 0, spring reset"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 0.0
      y: 0.0
      vx: -0.5
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 1.09
      y: 0.0
      vx: 0.5
      vy: 0.2
      w: 0.0
      R: 0.6
      fixed: false
    shift: 0.0
    xi: 0.05
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 0.0
      fy: 0.0
      torque_i: 0.0
      torque_j: 0.0
      f_n: 0.0
      f_t: 0.0
      xi: 0.0
      sliding: true
      vt_previous: 0.0
      delta: 0.009999999999999898
      c: 43.05873524393269
      v_n: 1.0
      v_t: 0.2
      clipped: true
      xi_advanced: 0.0502
      f_t_trial: -25.1
      f_t_cap: 0.0
      scale:
        force: 43.91146624788763
        torque: 26.34687974873258
        spring: 0.0502
  - name: "opening_unclipped_attracts"
    why: "the same unloading without clipping: the dashpot pulls, the cap uses |f_n|"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 1.0
      clip: false
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 0.0
      y: 0.0
      vx: -0.5
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 1.09
      y: 0.0
      vx: 0.5
      vy: 0.2
      w: 0.0
      R: 0.6
      fixed: false
    shift: 0.0
    xi: 0.05
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: -33.05873524393279
      fy: -16.529367621966394
      torque_i: 8.182036972873366
      torque_j: 9.834973735070006
      f_n: -33.05873524393279
      f_t: -16.529367621966394
      xi: 0.03305873524393279
      sliding: true
      vt_previous: 0.0
      delta: 0.009999999999999898
      c: 43.05873524393269
      v_n: 1.0
      v_t: 0.2
      clipped: false
      xi_advanced: 0.0502
      f_t_trial: -25.1
      f_t_cap: 16.529367621966394
      scale:
        force: 43.91146624788763
        torque: 26.34687974873258
        spring: 0.0502
  - name: "oblique_stick"
    why: "oblique contact with sliding velocity below the cap: the spring advances and sticks"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.5
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 3.0
      y: 2.0
      vx: 0.1
      vy: -0.2
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 3.55
      y: 2.8
      vx: -0.3
      vy: 0.1
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: -0.002
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 15.679334807568027
      fy: 24.13053134182146
      torque_i: -0.3641621959736899
      torque_j: -0.3641621959736899
      f_n: 28.76736457105141
      f_t: 0.7502122917270667
      xi: -0.0015004245834541335
      sliding: false
      vt_previous: 0.0
      delta: 0.029175608052620303
      c: 19.816636488030056
      v_n: 0.02060104810498423
      v_t: 0.4995754165458666
      clipped: false
      xi_advanced: -0.0015004245834541335
      f_t_trial: 0.7502122917270667
      f_t_cap: 14.383682285525705
      scale:
        force: 29.1756080526203
        torque: 14.58780402631015
        spring: 0.029175608052620303
  - name: "slide_cap_on_total"
    why: "spring beyond the cap while closing: slides at mu (k_n delta - c v_n)"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.8
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 0.0
      y: 0.0
      vx: 0.2
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 0.3
      y: 0.9
      vx: 0.1
      vy: -0.3
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.08
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 48.49606963730684
      fy: 48.49606963730684
      torque_i: 14.548820891192053
      torque_j: 14.548820891192053
      f_n: 61.34321504801019
      f_t: -30.671607524005093
      xi: 0.061343215048010186
      sliding: true
      vt_previous: 0.0
      delta: 0.05131670194948618
      c: 31.70661838084809
      v_n: -0.31622776601683794
      v_t: 1.4628472785736255e-17
      clipped: false
      xi_advanced: 0.08
      f_t_trial: -40.0
      f_t_cap: 30.671607524005093
      scale:
        force: 61.34321504801019
        torque: 30.671607524005093
        spring: 0.08
  - name: "slide_cap_on_elastic"
    why: "the same state with the cap on k_n delta only"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.8
      density: 1.0
      clip: true
      coulomb: "elastic"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 0.0
      y: 0.0
      vx: 0.2
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 0.3
      y: 0.9
      vx: 0.1
      vy: -0.3
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.08
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 43.74007688017963
      fy: 50.081400556349244
      torque_i: 12.170824512628446
      torque_j: 12.170824512628446
      f_n: 61.34321504801019
      f_t: -25.65835097474309
      xi: 0.05131670194948618
      sliding: true
      vt_previous: 0.0
      delta: 0.05131670194948618
      c: 31.70661838084809
      v_n: -0.31622776601683794
      v_t: 1.4628472785736255e-17
      clipped: false
      xi_advanced: 0.08
      f_t_trial: -40.0
      f_t_cap: 25.65835097474309
      scale:
        force: 61.34321504801019
        torque: 30.671607524005093
        spring: 0.08
  - name: "rotating_midpoint_lever"
    why: "spins only: v_t = -(a_i w_i + a_j w_j), arms R - delta/2"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.3
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 5.0
      y: 5.0
      vx: 0.0
      vy: 0.0
      w: 3.0
      R: 0.4
      fixed: false
    disc_j:
      x: 5.35
      y: 5.6
      vx: 0.0
      vy: 0.0
      w: -1.5
      R: 0.3
      fixed: false
    shift: 0.0
    xi: 0.001
    vt_previous: 0.0
    touching: true
    dt_inc: 0.002
    expected:
      touching: true
      fx: 2.497257064607641
      fy: 4.769166096884715
      torque_i: -0.09772528005275082
      torque_j: -0.07312861509231407
      f_n: 5.377800527510272
      f_t: 0.24596664960436737
      xi: -0.0004919332992087348
      sliding: false
      vt_previous: 0.0
      delta: 0.005377800527510272
      c: 8.071187351613016
      v_n: 0.0
      v_t: -0.7459666496043674
      clipped: false
      xi_advanced: -0.0004919332992087348
      f_t_trial: 0.24596664960436737
      f_t_cap: 2.688900263755136
      scale:
        force: 6.020836587011909
        torque: 2.408334634804764
        spring: 0.0060208365870119095
  - name: "rotating_radius_lever"
    why: "the same spins with arms R (LAMMPS): different v_t and torques"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.3
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "radius"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 5.0
      y: 5.0
      vx: 0.0
      vy: 0.0
      w: 3.0
      R: 0.4
      fixed: false
    disc_j:
      x: 5.35
      y: 5.6
      vx: 0.0
      vy: 0.0
      w: -1.5
      R: 0.3
      fixed: false
    shift: 0.0
    xi: 0.001
    vt_previous: 0.0
    touching: true
    dt_inc: 0.002
    expected:
      touching: true
      fx: 2.493773141635963
      fy: 4.77119838528486
      torque_i: -0.10000000000000005
      torque_j: -0.07500000000000002
      f_n: 5.377800527510272
      f_t: 0.2500000000000001
      xi: -0.0005000000000000002
      sliding: false
      vt_previous: 0.0
      delta: 0.005377800527510272
      c: 8.071187351613016
      v_n: 0.0
      v_t: -0.7500000000000001
      clipped: false
      xi_advanced: -0.0005000000000000002
      f_t_trial: 0.2500000000000001
      f_t_cap: 2.688900263755136
      scale:
        force: 6.053390513709763
        torque: 2.4213562054839053
        spring: 0.006053390513709764
  - name: "periodic_image"
    why: "i near x = 0, j near x = W = 20: the separation uses j's image (shift = -W)"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.6
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 0.25
      y: 3.0
      vx: 0.1
      vy: 0.05
      w: 0.4
      R: 0.5
      fixed: false
    disc_j:
      x: 19.375
      y: 3.25
      vx: -0.1
      vy: 0.0
      w: -0.2
      R: 0.45
      fixed: false
    shift: -20.0
    xi: 0.0015
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: -34.37938372910348
      fy: 10.601142721571106
      torque_i: 0.35928971266624293
      torque_j: 0.3218642364326052
      f_n: 35.96895864613736
      f_t: -0.7485095246727551
      xi: 0.0014970190493455104
      sliding: false
      vt_previous: 0.0
      delta: 0.03998626383993523
      c: 22.49724866894297
      v_n: 0.17856873313329574
      v_t: -0.0029809506544897072
      clipped: false
      xi_advanced: 0.0014970190493455104
      f_t_trial: -0.7485095246727551
      f_t_cap: 17.98447932306868
      scale:
        force: 39.986263839935226
        torque: 19.993131919967613
        spring: 0.03998626383993523
  - name: "fixed_disc_below"
    why: "j rests on a fixed bottom grain i: c from the mobile disc's mass"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 2.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 4.0
      y: 0.0
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.6
      fixed: true
    disc_j:
      x: 4.4
      y: 1.0
      vx: 0.05
      vy: -0.1
      w: 0.7
      R: 0.5
      fixed: false
    shift: 0.0
    xi: -0.001
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 10.054624219323848
      fy: 27.055731558030796
      torque_i: -0.4194723129112171
      torque_j: -0.3481960909772627
      f_n: 28.854809795781353
      f_t: 0.7127622193395443
      xi: -0.0014255244386790888
      sliding: false
      vt_previous: 0.0
      delta: 0.02296703857309904
      c: 79.26654595212023
      v_n: -0.07427813527082072
      v_t: -0.4255244386790887
      clipped: false
      xi_advanced: -0.0014255244386790888
      f_t_trial: 0.7127622193395443
      f_t_cap: 14.427404897890677
      scale:
        force: 34.23987146258267
        torque: 20.5439228775496
        spring: 0.034239871462582665
  - name: "k_t_zero"
    why: "no tangential spring: no tangential force, the spring still advances"
    law:
      k_n: 1000.0
      k_t: 0.0
      mu: 0.5
      damping:
        zeta: 0.5
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 0.0
      y: 0.0
      vx: 0.0
      vy: 0.3
      w: 1.0
      R: 0.5
      fixed: false
    disc_j:
      x: 0.97
      y: 0.1
      vx: 0.0
      vy: -0.2
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.002
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 25.73866005865475
      fy: 2.6534701091396653
      torque_i: 0.0
      torque_j: 0.0
      f_n: 25.875075366751826
      f_t: 0.0
      xi: 0.001015065529201156
      sliding: false
      vt_previous: 0.0
      delta: 0.024858984556592478
      c: 19.816636488030056
      v_n: -0.05127463536877735
      v_t: -0.984934470798844
      clipped: false
      xi_advanced: 0.001015065529201156
      f_t_trial: 0.0
      f_t_cap: 12.937537683375913
      scale:
        force: 25.875075366751826
        torque: 12.937537683375913
        spring: 0.025875075366751828
  - name: "mu_zero"
    why: "frictionless at rest: any spring slides at cap 0 and is truncated to 0"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.0
      damping:
        zeta: 1.0
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 0.0
      y: 0.0
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 0.6
      y: 0.78
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.01
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 9.710760849692381
      fy: 12.623989104600096
      torque_i: 0.0
      torque_j: 0.0
      f_n: 15.926831988596483
      f_t: 0.0
      xi: 0.0
      sliding: true
      vt_previous: 0.0
      delta: 0.01592683198859648
      c: 39.63327297606011
      v_n: 0.0
      v_t: 0.0
      clipped: false
      xi_advanced: 0.01
      f_t_trial: -5.0
      f_t_cap: 0.0
      scale:
        force: 15.926831988596483
        torque: 7.963415994298241
        spring: 0.01592683198859648
      frozen:
        stick:
          fx: 13.67388079521538
          fy: 9.575435300351634
          torque_i: 2.460182920028509
          torque_j: 2.460182920028509
          f_t: -5.0
        slide_plus:
          fx: 9.710760849692381
          fy: 12.623989104600096
          torque_i: 0.0
          torque_j: 0.0
          f_t: 0.0
        slide_minus:
          fx: 9.710760849692381
          fy: 12.623989104600096
          torque_i: 0.0
          torque_j: 0.0
          f_t: 0.0
  - name: "static_oblique_stick"
    why: "at rest on a 5-12-13 line with a spring inside the cap"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 2.0
      y: 2.0
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 2.3759765625
      y: 2.90234375
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.0035
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 10.25420673076923
      fy: 20.060096153846153
      torque_i: 0.8553466796875
      torque_j: 0.8553466796875
      f_n: 22.4609375
      f_t: -1.75
      xi: 0.0035
      sliding: false
      vt_previous: 0.0
      delta: 0.0224609375
      c: 39.63327297606011
      v_n: 0.0
      v_t: 0.0
      clipped: false
      xi_advanced: 0.0035
      f_t_trial: -1.75
      f_t_cap: 11.23046875
      scale:
        force: 22.4609375
        torque: 11.23046875
        spring: 0.0224609375
      frozen:
        stick:
          fx: 10.25420673076923
          fy: 20.060096153846153
          torque_i: 0.8553466796875
          torque_j: 0.8553466796875
          f_t: -1.75
        slide_plus:
          fx: -1.7277644230769231
          fy: 25.052584134615383
          torque_i: -5.489110946655273
          torque_j: -5.489110946655273
          f_t: 11.23046875
        slide_minus:
          fx: 19.005408653846153
          fy: 16.41376201923077
          torque_i: 5.489110946655273
          torque_j: 5.489110946655273
          f_t: -11.23046875
  - name: "static_slide"
    why: "at rest with a spring beyond the cap: slides at mu k_n delta"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 1.0
      y: 1.0
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 1.7
      y: 1.68
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.55
      fixed: false
    shift: 0.0
    xi: -0.1
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 27.330865663982575
      fy: 78.19664342750569
      torque_i: -17.150203772628767
      torque_j: -19.002457975117068
      f_n: 74.09016809953197
      f_t: 37.04508404976598
      xi: -0.07409016809953196
      sliding: true
      vt_previous: 0.0
      delta: 0.07409016809953196
      c: 41.473576120451035
      v_n: 0.0
      v_t: 0.0
      clipped: false
      xi_advanced: -0.1
      f_t_trial: 50.0
      f_t_cap: 37.04508404976598
      scale:
        force: 74.09016809953197
        torque: 40.74959245474259
        spring: 0.1
      frozen:
        stick:
          fx: 18.304065689025887
          fy: 87.48893751937287
          torque_i: -23.147745797511703
          torque_j: -25.647745797511703
          f_t: 50.0
        slide_plus:
          fx: 27.330865663982575
          fy: 78.19664342750569
          torque_i: -17.150203772628767
          torque_j: -19.002457975117068
          f_t: 37.04508404976598
        slide_minus:
          fx: 78.9558341403941
          fy: 25.053293525317358
          torque_i: 17.150203772628767
          torque_j: 19.002457975117068
          f_t: -37.04508404976598
  - name: "static_exactly_at_cap_sticks"
    why: "dyadic numbers, |k_t xi| = mu k_n delta exactly: the cap is not exceeded, sticks"
    law:
      k_n: 1024.0
      k_t: 512.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 0.0
      y: 0.0
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 0.0
      y: 0.984375
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: -0.015625
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: -8.0
      fy: 16.0
      torque_i: -3.9375
      torque_j: -3.9375
      f_n: 16.0
      f_t: 8.0
      xi: -0.015625
      sliding: false
      vt_previous: 0.0
      delta: 0.015625
      c: 40.10605239409601
      v_n: 0.0
      v_t: 0.0
      clipped: false
      xi_advanced: -0.015625
      f_t_trial: 8.0
      f_t_cap: 8.0
      scale:
        force: 16.0
        torque: 8.0
        spring: 0.015625
      frozen:
        stick:
          fx: -8.0
          fy: 16.0
          torque_i: -3.9375
          torque_j: -3.9375
          f_t: 8.0
        slide_plus:
          fx: -8.0
          fy: 16.0
          torque_i: -3.9375
          torque_j: -3.9375
          f_t: 8.0
        slide_minus:
          fx: 8.0
          fy: 16.0
          torque_i: 3.9375
          torque_j: 3.9375
          f_t: -8.0
  - name: "static_on_fixed_disc"
    why: "mobile i resting on a fixed j at rest, spring beyond the cap"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 7.0
      y: 1.9
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 7.2
      y: 1.0
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.45
      fixed: true
    shift: 0.0
    xi: 0.04
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: -7.6049186596542135
      fy: -30.419674638616883
      torque_i: 6.814750289089979
      torque_j: 6.1136114323221955
      f_n: 28.045554270711328
      f_t: -14.022777135355664
      xi: 0.02804555427071133
      sliding: true
      vt_previous: 0.0
      delta: 0.02804555427071133
      c: 56.049912163979286
      v_n: 0.0
      v_t: 0.0
      clipped: false
      xi_advanced: 0.04
      f_t_trial: -20.0
      f_t_cap: 14.022777135355664
      scale:
        force: 28.045554270711328
        torque: 14.022777135355664
        spring: 0.04
      frozen:
        stick:
          fx: -13.439806275955673
          fy: -31.71631633112832
          torque_i: 9.719544457292887
          torque_j: 8.719544457292887
          f_t: -20.0
        slide_plus:
          fx: 19.772788515100977
          fy: -24.335739710893503
          torque_i: -6.814750289089979
          torque_j: -6.1136114323221955
          f_t: 14.022777135355664
        slide_minus:
          fx: -7.6049186596542135
          fy: -30.419674638616883
          torque_i: 6.814750289089979
          torque_j: 6.1136114323221955
          f_t: -14.022777135355664
  - name: "static_radius_lever_on_fixed_disc"
    why: "mobile i at rest on a fixed j with arms R (the LAMMPS law's lever), spring inside the cap"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "radius"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 7.0
      y: 1.9
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 7.2
      y: 1.0
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.45
      fixed: true
    shift: 0.0
    xi: 0.004
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 4.131560807355476
      fy: -27.811568090392505
      torque_i: 1.0
      torque_j: 0.9
      f_n: 28.045554270711328
      f_t: -2.0
      xi: 0.004
      sliding: false
      vt_previous: 0.0
      delta: 0.02804555427071133
      c: 56.049912163979286
      v_n: 0.0
      v_t: 0.0
      clipped: false
      xi_advanced: 0.004
      f_t_trial: -2.0
      f_t_cap: 14.022777135355664
      scale:
        force: 28.045554270711328
        torque: 14.022777135355664
        spring: 0.02804555427071133
      frozen:
        stick:
          fx: 4.131560807355476
          fy: -27.811568090392505
          torque_i: 1.0
          torque_j: 0.9
          f_t: -2.0
        slide_plus:
          fx: 19.772788515100977
          fy: -24.335739710893503
          torque_i: -7.011388567677832
          torque_j: -6.310249710910049
          f_t: 14.022777135355664
        slide_minus:
          fx: -7.6049186596542135
          fy: -30.419674638616883
          torque_i: 7.011388567677832
          torque_j: 6.310249710910049
          f_t: -14.022777135355664
  - name: "lammps_deck"
    why: "the LAMMPS law: gamma_n damping, no clipping, arms R, closing with spin"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        gamma_n: 40.0
      density: 1.0
      clip: false
      coulomb: "total"
      lever: "radius"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 0.0
      y: 0.0
      vx: 0.3
      vy: 0.0
      w: 2.0
      R: 0.5
      fixed: false
    disc_j:
      x: 0.8
      y: 0.55
      vx: -0.2
      vy: -0.1
      w: 1.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: -0.004
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 28.6073902330153
      fy: 22.88291463251714
      torque_i: -1.3247849452441012
      torque_j: -1.3247849452441012
      f_n: 36.537519584921256
      f_t: 2.6495698904882024
      xi: -0.005299139780976405
      sliding: false
      vt_previous: 0.0
      delta: 0.029175608052619994
      c: 15.707963267948966
      v_n: -0.4686738443883903
      v_t: -1.2991397809764043
      clipped: false
      xi_advanced: -0.005299139780976405
      f_t_trial: 2.6495698904882024
      f_t_cap: 18.268759792460628
      scale:
        force: 36.537519584921256
        torque: 18.268759792460628
        spring: 0.036537519584921255
  - name: "apart_forgets_history"
    why: "the gap has opened: no force, the spring and sliding flag are reset"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "linear"
    disc_i:
      x: 0.0
      y: 0.0
      vx: -0.1
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 1.01
      y: 0.0
      vx: 0.1
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.01
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: false
      fx: 0.0
      fy: 0.0
      torque_i: 0.0
      torque_j: 0.0
      f_n: 0.0
      f_t: 0.0
      xi: 0.0
      sliding: false
      vt_previous: 0.0
  - name: "hertz_head_on_compression_damped"
    why: "the head-on compression with the Hertz spring: k_n delta sqrt(delta / (R_i + R_j))"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.7
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "hertz"
    disc_i:
      x: 2.0
      y: 1.0
      vx: 0.6
      vy: 0.1
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 2.98
      y: 1.0
      vx: -0.4
      vy: 0.1
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.0
    vt_previous: 0.0
    touching: false
    dt_inc: 0.001
    expected:
      touching: true
      fx: 15.60637484640009
      fy: 0.0
      torque_i: 0.0
      torque_j: 0.0
      f_n: 15.60637484640009
      f_t: 0.0
      xi: 0.0
      sliding: false
      vt_previous: 0.0
      delta: 0.020000000000000018
      c: 27.743291083242074
      v_n: -1.0
      v_t: 0.0
      clipped: false
      xi_advanced: 0.0
      f_t_trial: 0.0
      f_t_cap: 7.803187423200045
      scale:
        force: 15.60637484640009
        torque: 7.803187423200045
        spring: 0.01560637484640009
  - name: "hertz_oblique_stick"
    why: "the oblique stick with the Hertz spring and unequal discs"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.5
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "hertz"
    disc_i:
      x: 3.0
      y: 2.0
      vx: 0.02
      vy: -0.04
      w: 0.0
      R: 0.45
      fixed: false
    disc_j:
      x: 3.45
      y: 2.75
      vx: -0.06
      vy: 0.02
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: -0.0002
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 10.811999509815582
      fy: 18.117697579520808
      torque_i: -0.020725503953622947
      torque_j: -0.023238774469056568
      f_n: 21.09852536012299
      f_t: 0.05026541030867244
      xi: -0.00010053082061734488
      sliding: false
      vt_previous: 0.0
      delta: 0.07535721577320485
      c: 18.74770722411914
      v_n: 0.010289915108550514
      v_t: 0.09946917938265512
      clipped: false
      xi_advanced: -0.00010053082061734488
      f_t_trial: 0.05026541030867244
      f_t_cap: 10.549262680061496
      scale:
        force: 21.22391333661448
        torque: 10.61195666830724
        spring: 0.02122391333661448
  - name: "hertz_slide_cap_on_elastic"
    why: "spring beyond the cap with the cap on the Hertz force alone"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.8
      density: 1.0
      clip: true
      coulomb: "elastic"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "hertz"
    disc_i:
      x: 0.0
      y: 0.0
      vx: 0.2
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 0.3
      y: 0.9
      vx: 0.1
      vy: -0.3
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.08
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 11.03851466829436
      fy: 14.735010620607925
      torque_i: 2.7570800076412736
      torque_j: 2.7570800076412736
      f_n: 17.469543306066498
      f_t: -5.812435010307243
      xi: 0.011624870020614485
      sliding: true
      vt_previous: 0.0
      delta: 0.05131670194948618
      c: 31.70661838084809
      v_n: -0.31622776601683794
      v_t: 1.4628472785736255e-17
      clipped: false
      xi_advanced: 0.08
      f_t_trial: -40.0
      f_t_cap: 5.812435010307243
      scale:
        force: 40.15811388300842
        torque: 20.07905694150421
        spring: 0.08
  - name: "hertz_static_slide"
    why: "at rest with a spring beyond the cap: slides at mu f(delta) of the Hertz spring"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "hertz"
    disc_i:
      x: 1.0
      y: 1.0
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 1.7
      y: 1.68
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.55
      fixed: false
    shift: 0.0
    xi: -0.1
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 7.260040243475267
      fy: 20.7717818077209
      torque_i: -4.555697982781815
      torque_j: -5.047721917059634
      f_n: 19.680957371112726
      f_t: 9.840478685556363
      xi: -0.019680957371112726
      sliding: true
      vt_previous: 0.0
      delta: 0.07409016809953196
      c: 41.473576120451035
      v_n: 0.0
      v_t: 0.0
      clipped: false
      xi_advanced: -0.1
      f_t_trial: 50.0
      f_t_cap: 9.840478685556363
      scale:
        force: 50.0
        torque: 27.500000000000004
        spring: 0.1
      frozen:
        stick:
          fx: -20.722539295293878
          fy: 49.57737839174796
          torque_i: -23.147745797511703
          torque_j: -25.647745797511703
          f_t: 50.0
        slide_plus:
          fx: 7.260040243475267
          fy: 20.7717818077209
          torque_i: -4.555697982781815
          torque_j: -5.047721917059634
          f_t: 9.840478685556363
        slide_minus:
          fx: 20.97344959226188
          fy: 6.655036889852327
          torque_i: 4.555697982781815
          torque_j: 5.047721917059634
          f_t: -9.840478685556363
  - name: "hertz_static_on_fixed_disc"
    why: "mobile i at rest on a fixed j, Hertz spring, spring inside the cap"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "hertz"
    disc_i:
      x: 7.0
      y: 1.9
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 7.2
      y: 1.0
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.45
      fixed: true
    shift: 0.0
    xi: 0.0004
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 0.850095854159309
      fy: -4.747385789446175
      torque_i: 0.09719544457292888
      torque_j: 0.08719544457292887
      f_n: 4.818748260191056
      f_t: -0.2
      xi: 0.0004
      sliding: false
      vt_previous: 0.0
      delta: 0.02804555427071133
      c: 56.049912163979286
      v_n: 0.0
      v_t: 0.0
      clipped: false
      xi_advanced: 0.0004
      f_t_trial: -0.2
      f_t_cap: 2.409374130095528
      scale:
        force: 4.818748260191056
        torque: 2.409374130095528
        spring: 0.004818748260191056
      frozen:
        stick:
          fx: 0.850095854159309
          fy: -4.747385789446175
          torque_i: 0.09719544457292888
          torque_j: 0.08719544457292887
          f_t: -0.2
        slide_plus:
          fx: 3.397333115137321
          fy: -4.181333064784393
          torque_i: -1.170900948585743
          torque_j: -1.0504322420809664
          f_t: 2.409374130095528
        slide_minus:
          fx: -1.306666582745122
          fy: -5.226666330980493
          torque_i: 1.170900948585743
          torque_j: 1.0504322420809664
          f_t: -2.409374130095528
  - name: "hertz_mindlin_static_on_fixed_disc"
    why: "the same with Mindlin's k_t(delta) = 1.5 k_t sqrt(delta / (R_i + R_j)), spring inside the cap"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "rectangle"
      normal_law: "hertz"
      tangential_law: "mindlin"
    disc_i:
      x: 7.0
      y: 1.9
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 7.2
      y: 1.0
      vx: 0.0
      vy: 0.0
      w: 0.0
      R: 0.45
      fixed: true
    shift: 0.0
    xi: 0.004
    vt_previous: 0.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 0.542151943501228
      fy: -4.815817769592415
      torque_i: 0.25049979842442494
      torque_j: 0.22472700634295378
      f_n: 4.818748260191056
      f_t: -0.515455841629423
      xi: 0.004
      sliding: false
      vt_previous: 0.0
      delta: 0.02804555427071133
      c: 56.049912163979286
      v_n: 0.0
      v_t: 0.0
      clipped: false
      xi_advanced: 0.004
      f_t_trial: -0.515455841629423
      f_t_cap: 2.409374130095528
      scale:
        force: 4.818748260191056
        torque: 2.409374130095528
        spring: 0.004818748260191056
      frozen:
        stick:
          fx: 0.542151943501228
          fy: -4.815817769592415
          torque_i: 0.25049979842442494
          torque_j: 0.22472700634295378
          f_t: -0.515455841629423
        slide_plus:
          fx: 3.397333115137321
          fy: -4.181333064784393
          torque_i: -1.170900948585743
          torque_j: -1.0504322420809664
          f_t: 2.409374130095528
        slide_minus:
          fx: -1.306666582745122
          fy: -5.226666330980493
          torque_i: 1.170900948585743
          torque_j: 1.0504322420809664
          f_t: -2.409374130095528
  - name: "trapezoid_stick"
    why: "the oblique stick with the trapezoid spring: xi + (v_t(t) + v_t) dt / 2"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.5
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "trapezoid"
      normal_law: "linear"
    disc_i:
      x: 3.0
      y: 2.0
      vx: 0.1
      vy: -0.2
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 3.55
      y: 2.8
      vx: -0.3
      vy: 0.1
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: -0.002
    vt_previous: 0.45
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 15.669121752157167
      fy: 24.137552817416427
      torque_i: -0.3701783239266498
      torque_j: -0.3701783239266498
      f_n: 28.76736457105141
      f_t: 0.7626061458635334
      xi: -0.0015252122917270667
      sliding: false
      vt_previous: 0.4995754165458666
      delta: 0.029175608052620303
      c: 19.816636488030056
      v_n: 0.02060104810498423
      v_t: 0.4995754165458666
      clipped: false
      xi_advanced: -0.0015252122917270667
      f_t_trial: 0.7626061458635334
      f_t_cap: 14.383682285525705
      scale:
        force: 29.1756080526203
        torque: 14.58780402631015
        spring: 0.029175608052620303
  - name: "trapezoid_first_evaluation"
    why: "a new contact under the trapezoid spring: v_t(t) = v_t (the rectangle for one step), whatever the record holds"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.5
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "trapezoid"
      normal_law: "linear"
    disc_i:
      x: 3.0
      y: 2.0
      vx: 0.1
      vy: -0.2
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 3.55
      y: 2.8
      vx: -0.3
      vy: 0.1
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.0
    vt_previous: -0.7
    touching: false
    dt_inc: 0.001
    expected:
      touching: true
      fx: 16.503376731767396
      fy: 23.564002518934394
      torque_i: 0.12124999999999997
      torque_j: 0.12124999999999997
      f_n: 28.76736457105141
      f_t: -0.2497877082729333
      xi: 0.0004995754165458666
      sliding: false
      vt_previous: 0.4995754165458666
      delta: 0.029175608052620303
      c: 19.816636488030056
      v_n: 0.02060104810498423
      v_t: 0.4995754165458666
      clipped: false
      xi_advanced: 0.0004995754165458666
      f_t_trial: -0.2497877082729333
      f_t_cap: 14.383682285525705
      scale:
        force: 29.1756080526203
        torque: 14.58780402631015
        spring: 0.029175608052620303
  - name: "trapezoid_slide"
    why: "spring beyond the cap with the trapezoid: slides at mu N, v_t kept for the next step"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.8
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "trapezoid"
      normal_law: "linear"
    disc_i:
      x: 0.0
      y: 0.0
      vx: 0.2
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 0.3
      y: 0.9
      vx: 0.1
      vy: -0.3
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.08
    vt_previous: -2.0
    touching: true
    dt_inc: 0.001
    expected:
      touching: true
      fx: 48.49606963730684
      fy: 48.49606963730684
      torque_i: 14.548820891192053
      torque_j: 14.548820891192053
      f_n: 61.34321504801019
      f_t: -30.671607524005093
      xi: 0.061343215048010186
      sliding: true
      vt_previous: 1.4628472785736255e-17
      delta: 0.05131670194948618
      c: 31.70661838084809
      v_n: -0.31622776601683794
      v_t: 1.4628472785736255e-17
      clipped: false
      xi_advanced: 0.079
      f_t_trial: -39.5
      f_t_cap: 30.671607524005093
      scale:
        force: 63.41323676169618
        torque: 31.70661838084809
        spring: 0.08
  - name: "trapezoid_rotating_radius_lever"
    why: "spins with arms R and the trapezoid: v_t(t) of the opposite sign nearly cancels"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 0.3
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "radius"
      tangential_spring: "trapezoid"
      normal_law: "linear"
    disc_i:
      x: 5.0
      y: 5.0
      vx: 0.0
      vy: 0.0
      w: 3.0
      R: 0.4
      fixed: false
    disc_j:
      x: 5.35
      y: 5.6
      vx: 0.0
      vy: 0.0
      w: -1.5
      R: 0.3
      fixed: false
    shift: 0.0
    xi: 0.001
    vt_previous: 1.25
    touching: true
    dt_inc: 0.002
    expected:
      touching: true
      fx: 3.3575520425343965
      fy: 4.267327359760774
      torque_i: 0.3
      torque_j: 0.22499999999999998
      f_n: 5.377800527510272
      f_t: -0.75
      xi: 0.0015
      sliding: false
      vt_previous: -0.7500000000000001
      delta: 0.005377800527510272
      c: 8.071187351613016
      v_n: 0.0
      v_t: -0.7500000000000001
      clipped: false
      xi_advanced: 0.0015
      f_t_trial: -0.75
      f_t_cap: 2.688900263755136
      scale:
        force: 10.088984189516271
        torque: 4.035593675806509
        spring: 0.010088984189516271
  - name: "trapezoid_apart_forgets_v_t"
    why: "the gap has opened under the trapezoid: the spring, flag and v_t(t) are reset"
    law:
      k_n: 1000.0
      k_t: 500.0
      mu: 0.5
      damping:
        zeta: 1.0
      density: 1.0
      clip: true
      coulomb: "total"
      lever: "midpoint"
      tangential_spring: "trapezoid"
      normal_law: "linear"
    disc_i:
      x: 0.0
      y: 0.0
      vx: -0.1
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    disc_j:
      x: 1.01
      y: 0.0
      vx: 0.1
      vy: 0.0
      w: 0.0
      R: 0.5
      fixed: false
    shift: 0.0
    xi: 0.01
    vt_previous: 0.3
    touching: true
    dt_inc: 0.001
    expected:
      touching: false
      fx: 0.0
      fy: 0.0
      torque_i: 0.0
      torque_j: 0.0
      f_n: 0.0
      f_t: 0.0
      xi: 0.0
      sliding: false
      vt_previous: 0.0
