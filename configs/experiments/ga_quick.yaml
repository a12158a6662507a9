# The quick job's GA alone, as configs/quick.yaml was until session 8 (docs/search.md, "Measured on
# the quick job: the portfolio (session 8)"): the quick world and session 8's budget (15,360
# bodies), the paper's GA with P = 128 for 120 generations on the staged fitness, restart_stall 15, certify_top 8,
# certify_hall 8 and stop_certified. Measured on seeds 1 to 5: 3 certified walkers (seeds 3, 4, 5),
# 50 to 100 s of CPU; on seeds 6 to 10: 2 (9, 10). The GA part of the portfolio is this run.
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
  population: 128
  generations: 120
  seed: 1
  mutation_scale: mixed
  restart_stall: 15
  certify_top: 8
  certify_hall: 8
  stop_certified: true
genes:
  r_foot: {min: 0.05, max: 0.1}
  l_l1: {min: 0.25, max: 0.5}
  l_l2: {min: 0.25, max: 0.5}
  hip_len: {min: 0.05, max: 0.6}
  m_l1: {min: 0.2, max: 5}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
