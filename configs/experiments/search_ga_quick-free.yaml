# Search comparison, a third setting (docs/benchmarks.md, "The walker's world with the slope free"):
# the quick job's world (configs/quick.yaml: feet, short arms, the leg, hip and foot ranges that
# walkers need, the launch state evolved, the staged fitness, the certificate at both time steps and
# the run's end on the first certified gait) with the slope evolved too, 4 to 30 degrees, as in the
# free setting. This file: the paper's GA (P = 128, the quick job's mutation and restarts) alone.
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
  algorithm: ga
  population: 128
  # A ceiling that the budget (max_evaluations) always meets first: CMA-ES's generations are 13 bodies.
  generations: 100000
  max_evaluations: 25600
  seed: 1
  mutation_scale: mixed
  restart_stall: 15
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
