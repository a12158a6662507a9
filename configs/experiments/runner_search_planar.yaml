# A search for a certified runner in the sagittal plane (body.planar: no roll, yaw or sideways
# motion): the setting of Owaki, Osuka and Ishiguro's 2D passive runner, from which the paper took its
# gene ranges. Otherwise configs/experiments/runner_search.yaml (the portfolio on the staged fitness
# crediting only runners, 25,600 bodies, the slope and launch state evolved).
# Experiment config for Makefile.experiments (seed and output folder are set there).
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
