# The quick job's world and session 8's budget (configs/quick.yaml had 15,360 bodies; the staged
# fitness, certify_top 8, certify_hall 8, stop_certified) searched by CMA-ES with BIPOP restarts instead of the GA (docs/search.md,
# "Measured on the quick job: other searches on its budget, and stopping on a certified gait (session 7)").
# A CMA-ES generation is lambda = 4 + floor(3 ln n) = 13 bodies for the n genes evolved here, so
# generations is only a ceiling that the budget (max_evaluations) always meets first. Measured on 5
# seeds: 3 certified walkers (seed 1: body 3,313, period 1, max |multiplier| 0.857; seed 2: body 3,624,
# 0.834; seed 5: body 2,294, 0.934), 33 to 55 s of CPU; seeds 3 and 4 find no walker in 15,360 bodies
# (590 and 367 s). The GA's quick job certifies the other three seeds (3, 4 and 5).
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
  algorithm: cmaes
  cmaes_sigma0: 0.3
  cmaes_restarts: bipop
  generations: 100000
  max_evaluations: 15360
  seed: 1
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
