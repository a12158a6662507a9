# The MAP-Elites planar runner search's resolved config (configs/experiments/runner_map_elites_planar.yaml,
# seed 1, session 16), as its run directory wrote it: the world of planar_runner_transient.json.
world:
  slope_deg: 20
  gravity: 9.8100000000000005
  friction: 1
  contact_stiffness: 200000
  contact_damping: 1000
  time_step: 0.001
  feet: true
simulation:
  max_time: 20
  record_fps: 60
  touch_min_time: 0.02
  touch_force_fraction: 0.050000000000000003
  lift_clearance: 0.0050000000000000001
  pass_margin: 0.01
  speed_limit: 50
  stall_speed: 0.01
  stall_time: 2
  limit_cycle_tolerance: 0.02
body:
  arm_length_fraction: 0.5
  arm_mass_fraction: 0.5
  arm_radius_fraction: 1
  leg_compression_max: 0.10000000000000001
  leg_extension_max: 0.01
  hip_rest_deg: 0
  planar: true
  point_masses: false
  leg_mass_position: 0.5
  point_inertia: 9.9999999999999995e-07
  ignore_scuffing: false
  torso_spring_stiffness: 0
  torso_spring_damping: 0
  torso_height: 0
fitness:
  function: staged
  epsilon: 0.10000000000000001
  froude_target: 0.5
  roll_floor: 0.001
  hip_floor: 0.001
  froude_floor: 0.001
  cycle_scale: 0.02
  certified_scale: 0.02
  target_gait: run
evolution:
  algorithm: map_elites
  population: 64
  generations: 1000000
  crossover_rate: 0.69999999999999996
  mutation_rate: 0.25
  mutation_amount: 0.10000000000000001
  mutation_scale: value
  target_fitness: 0
  target_steps: 0
  max_evaluations: 25600
  wall_time_limit: 0
  seed: 1
  cmaes_sigma0: 0.29999999999999999
  cmaes_population: 0
  cmaes_restarts: bipop
  cmaes_tol_fun: 9.9999999999999998e-13
  cmaes_tol_x: 9.9999999999999998e-13
  cmaes_max_iter: 0
  refine_launch: false
  refine_evaluations: 30
  restart_stall: 0
  islands: 1
  certify_top: 8
  certify_hall: 8
  stop_certified: true
  certify_half_step: true
  map_elites:
    descriptor_x: flight_strides
    x_min: 0
    x_max: 1
    x_bins: 10
    descriptor_y: double_support_fraction
    y_min: 0
    y_max: 0.5
    y_bins: 10
    initial_batches: 4
    sigma_iso: 0.01
    sigma_line: 0.20000000000000001
genes:
  r_ini: {min: -5, max: 5, evolve: true}
  p_ini: {min: -20, max: 20, evolve: true}
  theta_ini: {min: 0, max: 40, evolve: true}
  m_h: {min: 1, max: 10, evolve: true}
  m_l1: {min: 0.20000000000000001, max: 5, evolve: true}
  m_l2: {min: 0.10000000000000001, max: 2, evolve: true}
  m_foot: {min: 0.050000000000000003, max: 1, evolve: true}
  r_l1: {min: 0.01, max: 0.050000000000000003, evolve: true}
  r_l2: {min: 0.01, max: 0.050000000000000003, evolve: true}
  r_foot: {min: 0.050000000000000003, max: 0.10000000000000001, evolve: true}
  l_l1: {min: 0.25, max: 0.5, evolve: true}
  l_l2: {min: 0.25, max: 0.5, evolve: true}
  hip_len: {min: 0.050000000000000003, max: 0.59999999999999998, evolve: true}
  k_leg: {min: 500, max: 20000, evolve: true}
  c_leg: {min: 0, max: 200, evolve: true}
  kappa_hip: {min: 0, max: 0.5, evolve: true}
  C_hip: {min: 0, max: 0.050000000000000003, evolve: true}
  WH_torso: {min: 0.050000000000000003, max: 0.29999999999999999, evolve: true}
  h_foot: {min: -0.10000000000000001, max: 0.10000000000000001, evolve: true}
  foot_x: {min: -0.050000000000000003, max: 0.14999999999999999, evolve: true}
  v_ini: {min: 0, max: 3, evolve: true}
  omega_ini: {min: -200, max: 200, evolve: true}
  slope: {min: 10, max: 30, evolve: true}
