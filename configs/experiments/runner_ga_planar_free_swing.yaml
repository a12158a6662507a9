# The paper's GA aimed at runners in the sagittal plane with the swing foot let through the incline
# (docs/search.md, "A certified runner: the GA in the plane with the swing foot free"). It is
# runner_map_elites_planar_free_swing.yaml's world (body.planar, body.ignore_scuffing, feet, short
# arms, the walker's leg, hip and foot ranges, the launch up to 3 m/s and the slope, 10 to 30
# degrees, evolved) searched by the quick job's GA (P = 128, mutation_scale mixed, restart_stall 15)
# instead of MAP-Elites: the staged fitness crediting only strides of class run
# (fitness.target_gait), the certificate at both time steps, the run's end on its first certified
# runner. Session 19 measured it (the GA had found most certified walkers in the walker's world with
# the slope free, docs/benchmarks.md). Experiment config for Makefile.experiments (runner-search
# mode planar-ga-free-swing; seed and output folder are set there).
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
  algorithm: ga
  population: 128
  # A ceiling that the budget (max_evaluations) always meets first.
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
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 10, max: 30}
