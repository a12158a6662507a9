# Versatility (Section IV's last step; Makefile.experiments versatility, docs/experiments.md): the
# first certified runner's body (configs/genomes/runner_planar.json: a period-1 run on 11.1 degrees,
# certified at 1 and 0.5 ms) frozen, and only its launch state and the incline evolved, now for
# walking: the staged fitness crediting strides of class walk only (fitness.target_gait), the
# certificate at both time steps, the run's end on its first certified walker. Its world is the one
# it was found in (configs/experiments/runner_ga_planar_free_swing.yaml: the sagittal plane, the swing
# foot let through the incline), searched by that run's GA; the incline from 2 degrees, where the
# planar walking models walk (docs/validation.md), to 30.
world:
  slope_deg: 5
  feet: true
simulation:
  max_time: 20
body:
  planar: true
  ignore_scuffing: true
  arm_length_fraction: 0.5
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
  base_genome: ../genomes/runner_planar.json
genes:
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 2, max: 30}
