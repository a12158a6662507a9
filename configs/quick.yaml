# The README's main job (scripts/demo): a small evolution, then the champion's video and the report.
# The reference walker's world (configs/reference.yaml): a 5 degree incline, feet, short arms, the
# leg, hip and foot ranges that walkers need, and the launch state (v_ini, omega_ini) evolved with the
# body. The paper's GA on eq. 1, P = 128 for 120 generations (15,360 bodies), with GA restarts
# (restart_stall 15: a line whose best has not risen 1% in 15 generations, none of its bodies alive
# at the timer, is drawn afresh) and the certified champion (certify_top 8: at the end the fittest of
# the 8 best distinct bodies with >= 20 class steps that the gait analysis certifies is the
# champion). Measured on 5 seeds (docs/search.md, "Measured on the quick job: P = 256, restarts and
# the certified champion"): 2 of 5 champions are certified walkers (seed 3: period 1, max
# |multiplier| 0.841; seed 4, the demo's: 0.898), against 1 of 5 without the two options; seeds 1
# and 5 walk to the timer uncertified, seed 2 stalls at 3 steps. 75 to 223 s of CPU (the most with
# a walking population and 8 certifications), so about 40 s to 2 minutes of wall time on 2 idle cores.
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
