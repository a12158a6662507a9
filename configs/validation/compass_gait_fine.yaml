# The compass gait (compass_gait.yaml, its body compass_gait.json) at a tenth of the time step,
# 0.01 ms, for its stride multipliers, as simplest_walker_fine.yaml is for the simplest walker: at
# 0.1 ms the stride map is noisy at the step grid and its Jacobian cannot be read (docs/validation.md).
# A 15-s life (about ten steps), each second ten times the cost of compass_gait.yaml's.
world:
  slope_deg: 3
  feet: false
  friction: 10
  # A stiff, heavily damped contact: the impact is nearly plastic and lasts ~1 ms (docs/validation.md).
  contact_stiffness: 1.0e8
  contact_damping: 1.0e5
  time_step: 1.0e-5
simulation:
  max_time: 15
  stall_time: 0
body:
  arm_mass_fraction: 0
  planar: true
  point_masses: true
  leg_mass_position: 0.5
  ignore_scuffing: true
genes:
  # Point masses on thin legs: the radii and masses go below the paper's search ranges.
  r_l1: {min: 0.001, max: 0.05}
  r_l2: {min: 0.001, max: 0.05}
  l_l1: {min: 0.1, max: 1.0}
  l_l2: {min: 0.1, max: 1.0}
  m_l1: {min: 0.001, max: 5}
  m_l2: {min: 0.001, max: 5}
  m_h: {min: 0.001, max: 20}
  WH_torso: {min: 0.01, max: 0.3}
  theta_ini: {min: -90, max: 90}
  p_ini: {min: -45, max: 45}
  v_ini: {evolve: true, min: -10, max: 10}
  omega_ini: {evolve: true, min: -2000, max: 2000}
