# runner_ga_free_swing.yaml on wide feet (body.foot_width 0.2 m: each foot a capsule along the hip
# axis) with the legs at least 0.4 m apart, so that the feet (0.2 m plus their caps of up to 0.1 m)
# never overlap: a body that could be built. Every 3D runner before fell over sideways on sphere
# feet, which give no base in single support (session 28, docs/search.md "Why no runner in 3D").
world:
  slope_deg: 20
  feet: true
simulation:
  max_time: 20
body:
  planar: false
  ignore_scuffing: true
  arm_length_fraction: 0.5
  foot_width: 0.2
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
  hip_len: {min: 0.4, max: 0.6}
  m_l1: {min: 0.2, max: 5}
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 10, max: 30}
