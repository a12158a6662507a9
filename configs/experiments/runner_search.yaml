# A search for a certified runner (issue 10's goal: a runner in at least one seed). The quick job's
# search (configs/quick.yaml: the portfolio of CMA-ES for 4,096 bodies, then the GA, on the staged
# fitness, 25,600 bodies, stopping on the first certified gait), but crediting only runners
# (fitness.target_gait: run): a walker scores eq. 1 alone, as a wheel does, and only a body of class
# run is certified or stops the run. The slope (10 to 30 degrees) and the launch state are evolved,
# the launch speed up to 3 m/s (Froude number 1 on 0.9 m legs).
# Experiment config for Makefile.experiments (seed and output folder are set there).
world:
  slope_deg: 20
  feet: true
simulation:
  max_time: 20
body:
  arm_length_fraction: 0.5
fitness:
  function: staged
  target_gait: run
evolution:
  algorithm: portfolio
  portfolio_cmaes_bodies: 4096
  cmaes_sigma0: 0.3
  cmaes_restarts: bipop
  population: 128
  generations: 100000
  max_evaluations: 25600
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
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 10, max: 30}
