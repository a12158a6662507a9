# The quick job's world and budget (configs/quick.yaml: 15,360 bodies, the staged fitness, certify_top 8,
# certify_hall 8, stop_certified) searched by the portfolio: CMA-ES with BIPOP restarts (as
# configs/experiments/cmaes_quick.yaml) for the first 4,096 bodies, then the quick job's GA (P = 128,
# restart_stall 15) for the rest, its generations counted from the hand-over (docs/search.md, "The
# portfolio: CMA-ES, then the GA"). generations is only a ceiling that the budget (max_evaluations)
# always meets first.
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
  generations: 100000
  max_evaluations: 15360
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
