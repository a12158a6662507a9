# The quick job (configs/quick.yaml) with GA restarts and the certified champion (docs/search.md,
# "GA restarts", "The certified champion", "Measured on the quick job: restarts and the certified
# champion"): the same world, GA, eq. 1 and budget (P = 128 x 120, 15,360 bodies), plus
# evolution.restart_stall 15 (a line whose best has not risen 1% in 15 generations, with no body at
# the timer, is drawn afresh) and evolution.certify_top 8 (at the end, the fittest of the 8 best
# distinct bodies with >= 20 class steps that the gait analysis certifies becomes the champion).
world:
  slope_deg: 5
  feet: true
simulation:
  # 20 double steps take about 15 s (0.75 s each): the timer leaves room for them.
  max_time: 20
body:
  arm_length_fraction: 0.5
fitness:
  function: walking
evolution:
  population: 128
  generations: 120
  seed: 1
  mutation_scale: mixed
  restart_stall: 15
  certify_top: 8
genes:
  r_foot: {min: 0.05, max: 0.1}
  l_l1: {min: 0.25, max: 0.5}
  l_l2: {min: 0.25, max: 0.5}
  hip_len: {min: 0.05, max: 0.6}
  m_l1: {min: 0.2, max: 5}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
