# search_ga-staged_free.yaml (the paper's GA with the quick job's GA settings on the staged
# fitness, in the free setting: Table I's genes and ranges, the incline and the launch state
# evolved) with evolution.restart_stall_timer: a line whose bodies live to the timer is restarted
# too after 40 generations without a 1% rise, unless a body of it is on a cycle (docs/search.md,
# "GA restarts"). Session 22, docs/benchmarks.md "Restarting a walker's stalled line". The seed
# and the budget come from the command line.
world:
  slope_deg: 25
simulation:
  max_time: 20
fitness:
  function: staged
evolution:
  algorithm: ga
  population: 128
  generations: 100000
  max_evaluations: 25600
  seed: 1
  mutation_scale: mixed
  restart_stall: 15
  restart_stall_timer: 40
  certify_top: 8
  certify_hall: 8
  stop_certified: true
  certify_half_step: true
genes:
  slope: {evolve: true, min: 4, max: 30}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
