# The world the 3D runner (configs/genomes/runner_3d.json) was found in:
# configs/experiments/runner_ga_wide_feet_overlapping.yaml without its search (docs/search.md, "Why
# no runner in 3D"): roll and yaw free, the swing foot let through the incline, wide feet (0.3 m
# capsules along the hip axis, which may overlap), short arms, contacts of 2.5e4 N/m. The slope and
# launch are the body's own genes.
world:
  slope_deg: 20
  feet: true
  contact_stiffness: 2.5e4
simulation:
  max_time: 20
body:
  planar: false
  ignore_scuffing: true
  arm_length_fraction: 0.5
  foot_width: 0.3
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
