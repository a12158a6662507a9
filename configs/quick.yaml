# The README's main job (scripts/demo): a small evolution, then the champion's video and the report.
# The reference walker's world (configs/reference.yaml): a 5 degree incline, feet, short arms, the
# leg, hip and foot ranges that walkers need, and the launch state (v_ini, omega_ini) evolved with the
# body. The paper's GA, P = 128 for at most 120 generations (15,360 bodies), on the staged fitness
# (eq. 1 until a body walks a cycle, then times 1 + class steps x its cycle's reward), with GA
# restarts (restart_stall 15: a line whose best has not risen 1% in 15 generations, none of its
# bodies alive at the timer, is drawn afresh), the first certified gait ends the run
# (stop_certified: after each generation its new walker closest to a cycle is analysed, and a
# certified one is the champion) and otherwise the certified champion at the end (certify_top 8:
# the fittest ever, then the hall of walkers, certify_hall 8: the 8 distinct bodies with >= 20 class
# steps of the whole run whose lives come closest to repeating, are analysed, and the first that the
# gait analysis certifies is the champion). Measured on 5 seeds (docs/search.md, "Measured on the
# quick job: other searches on its budget, and stopping on a certified gait (session 7)"): 3 of 5
# champions are certified walkers (seed 3: period 1, max |multiplier| 0.793; seed 4, the demo's:
# 0.821; seed 5: 0.476); seeds 1 and 2 find no walker (4 and 3 steps). 50 to 100 s of CPU, so
# about 30 s to 1 minute of wall time on 2 idle cores (the certification runs on one thread).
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
