# Search comparison, a third setting (docs/benchmarks.md, "The walker's world with the slope free"):
# the quick job's world (configs/quick.yaml: feet, short arms, the leg, hip and foot ranges that
# walkers need, the launch state evolved, the staged fitness, the certificate at both time steps and
# the run's end on the first certified gait) with the slope evolved too, 4 to 30 degrees, as in the
# free setting. This file: MAP-Elites over the left duty factor and the Froude number, as in the other settings.
# The seed and the budget (evolution.max_evaluations) come from the make target.
world:
  slope_deg: 5
  feet: true
simulation:
  # 20 double steps take about 15 s (0.75 s each): the timer leaves room for them.
  max_time: 20
body:
  arm_length_fraction: 0.5
fitness:
  function: staged
evolution:
  algorithm: map_elites
  population: 64
  map_elites: {descriptor_x: duty_factor_left, x_min: 0, x_max: 1, x_bins: 20, descriptor_y: froude, y_min: 0, y_max: 1, y_bins: 20}
  generations: 100000
  max_evaluations: 25600
  seed: 1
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
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 4, max: 30}
