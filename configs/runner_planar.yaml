# The world the planar runner (configs/genomes/runner_planar.json) was found in:
# configs/experiments/runner_ga_planar_free_swing.yaml without its search (docs/search.md, "A
# certified runner"): the sagittal plane, the swing foot let through the incline, feet, short arms.
# The slope and launch are the body's own genes.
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
genes:
  r_foot: {min: 0.05, max: 0.1}
  l_l1: {min: 0.25, max: 0.5}
  l_l2: {min: 0.25, max: 0.5}
  hip_len: {min: 0.05, max: 0.6}
  m_l1: {min: 0.2, max: 5}
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 10, max: 30}
