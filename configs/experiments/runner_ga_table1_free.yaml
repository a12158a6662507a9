# The GA of search_ga-staged_free.yaml (Table I's genes and ranges, the slope 4 to 30 degrees and the
# launch evolved, the quick job's GA settings, the staged fitness) aimed at runners
# (fitness.target_gait run, v_ini up to 3 m/s): session 20, docs/search.md "A certified runner"
# (on seeds 1 and 2, no runner).
world:
  slope_deg: 25
simulation:
  max_time: 20
fitness:
  function: staged
  target_gait: run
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
genes:
  slope: {evolve: true, min: 4, max: 30}
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
