# search_ga-staged-soft_free.yaml (the GA on the staged fitness, Table I's genes, the incline of 4
# to 30 degrees and the launch state evolved, contacts of 5e4 N/m, the champion certified at 1, 0.5
# and 0.25 ms) with the staged reward for walkers only (fitness.target_gait: walk): a hopping or
# skipping body scores eq. 1 alone, as a wheel does. On softer contacts two of five seeds of the
# free setting ended on fast hoppers and skippers whose distance won eq. 1 (docs/benchmarks.md,
# "Softer contacts in the paper setting (session 25)"). Session 26. The seed and the budget come
# from the command line.
world:
  slope_deg: 25
  contact_stiffness: 5.0e4
simulation:
  max_time: 20
fitness:
  function: staged
  target_gait: walk
evolution:
  algorithm: ga
  population: 128
  generations: 100000
  max_evaluations: 25600
  seed: 1
  mutation_scale: mixed
  restart_stall: 15
  certify_top: 8
  certify_hall: 8
  stop_certified: true
  certify_half_step: true
  certify_quarter_step: true
genes:
  slope: {evolve: true, min: 4, max: 30}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
