# A search for a certified runner in the sagittal plane by MAP-Elites (session 13): the archive
# keeps the best body of each (flight_strides, double_support_fraction) cell, so clean running
# (a flight phase in every stride, no double support: the cells at x near 1, y near 0) is kept as
# a stepping stone even while its bodies fall within a few strides, where the portfolio of
# runner_search_planar.yaml converged on skips and gallops (flight and double support in one
# stride; docs/search.md, "Searching for a runner"). Otherwise that config: the staged fitness
# crediting only runners, 25,600 bodies, the slope and launch state evolved; but the certificate
# here is at both time steps (certify_half_step), which runner_search_planar.yaml does not ask, so
# a runner certified at 1 ms only stops that search and not this one (build/bench/search_compare
# judges every run at 1 ms). Experiment config for Makefile.experiments (seed and output folder are set there).
world:
  slope_deg: 20
  feet: true
simulation:
  max_time: 20
body:
  planar: true
  arm_length_fraction: 0.5
fitness:
  function: staged
  target_gait: run
evolution:
  algorithm: map_elites
  population: 64
  generations: 1000000
  max_evaluations: 25600
  seed: 1
  map_elites: {descriptor_x: flight_strides, x_min: 0, x_max: 1, x_bins: 10, descriptor_y: double_support_fraction, y_min: 0, y_max: 0.5, y_bins: 10}
  certify_top: 8
  certify_hall: 8
  stop_certified: true
  certify_half_step: true
genes:
  r_foot: {min: 0.05, max: 0.1}
  l_l1: {min: 0.25, max: 0.5}
  l_l2: {min: 0.25, max: 0.5}
  hip_len: {min: 0.05, max: 0.6}
  m_l1: {min: 0.2, max: 5}
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 10, max: 30}
