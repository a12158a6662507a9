# Versatility in 3D (Section IV's last step; Makefile.experiments versatility, docs/experiments.md):
# the first certified runner in 3D (configs/genomes/runner_3d.json: a period-1 run on 10.7 degrees
# on wide feet, certified at 1, 0.5 and 0.25 ms) frozen, and only its launch state and the incline
# evolved, now for walking: the staged fitness crediting strides of class walk only
# (fitness.target_gait), the certificate at both time steps, the run's end on its first certified
# walker. Its world is the one it was found in (configs/experiments/runner_ga_wide_feet_overlapping.yaml:
# roll and yaw free, the swing foot let through the incline, feet 0.3 m wide, contacts of 2.5e4 N/m),
# searched by that run's GA; the incline from 2 degrees to 30.
world:
  slope_deg: 5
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
  target_gait: walk
evolution:
  algorithm: ga
  population: 128
  # A ceiling that the budget (max_evaluations) always meets first.
  generations: 100000
  max_evaluations: 25600
  mutation_scale: mixed
  restart_stall: 15
  certify_top: 8
  certify_hall: 8
  stop_certified: true
  certify_half_step: true
  base_genome: ../genomes/runner_3d.json
genes:
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 2, max: 30}
