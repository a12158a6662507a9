# runner_map_elites_planar.yaml with the swing foot let through the incline (body.ignore_scuffing,
# as the 2D literature's models do; docs/validation.md): pdw's legs cannot shorten to clear it.
# Session 14's test of the swing leg's clearance as what keeps a clean run from lasting
# (docs/search.md, "The swing foot let through, and a bisecting hip spring"). NOTE: a swinging
# foot makes no contact until it has passed the stance foot, so no double support is ever seen
# and the archive's y axis (double_support_fraction) stays near 0. Experiment config for
# Makefile.experiments (mode planar-me-free-swing; seed and output folder are set there).
world:
  slope_deg: 20
  feet: true
simulation:
  max_time: 20
body:
  planar: true
  ignore_scuffing: true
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
