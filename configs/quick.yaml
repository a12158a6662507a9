# The README's main job (scripts/demo): a small evolution, then the champion's video and the report.
# The reference walker's world (configs/reference.yaml): a 5 degree incline, feet, short arms, the
# leg, hip and foot ranges that walkers need, and the launch state (v_ini, omega_ini) evolved with the
# body. The search is the portfolio (docs/search.md, "The portfolio: CMA-ES, then the GA"): CMA-ES
# with BIPOP restarts (sigma0 0.3) for the first 4,096 bodies, then the paper's GA (P = 128,
# restart_stall 15: a line whose best has not risen 1% in 15 generations, none of its bodies alive at
# the timer, is drawn afresh) for the rest of a budget of 25,600 bodies (the paper's 256 x 100), on
# the staged fitness (eq. 1 until a body walks a cycle, then times 1 + class steps x its cycle's
# reward). The first certified gait ends the run (stop_certified: after each generation its new
# walker closest to a cycle is analysed, and a certified one is the champion); otherwise the
# certified champion at the end (certify_top 8 of the fittest ever, then the hall of the run's 8
# walkers closest to a cycle, certify_hall 8). A certificate counts only if it holds at half the
# time step too (certify_half_step: at 1 ms alone, 7 of the 9 walkers of session 9 were orbits of
# the step grid), and since session 24 at a quarter of it (certify_quarter_step: the champions of
# seeds 1 and 3 at 1 and 0.5 ms lost their orbits at 0.25 ms). Measured (docs/benchmarks.md, "The
# quick job at three steps"): seeds 1 to 5 all end on a walker certified at 1, 0.5 and 0.25 ms,
# period 1 (max |multiplier| at 1 / 0.5 / 0.25 ms: seed 1 0.872 / 0.978 / 0.725, 2, the demo's,
# 0.834 / 0.968 / 0.906, 3 0.873 / 0.901 / 0.923, 4 0.740 / 0.872 / 0.952, 5 0.949 / 0.967 /
# 0.981); with --workers 2 the demo's seed 2 takes 41 s of wall time, seed 4 the longest, 115 s.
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
  algorithm: portfolio
  portfolio_cmaes_bodies: 4096
  cmaes_sigma0: 0.3
  cmaes_restarts: bipop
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
  certify_quarter_step: true
genes:
  r_foot: {min: 0.05, max: 0.1}
  l_l1: {min: 0.25, max: 0.5}
  l_l2: {min: 0.25, max: 0.5}
  hip_len: {min: 0.05, max: 0.6}
  m_l1: {min: 0.2, max: 5}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
