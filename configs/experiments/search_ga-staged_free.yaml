# The paper's GA with the settings of the quick job's GA phase (configs/quick.yaml: P = 128, mixed
# mutation, restarts after 15 stalled generations, the staged fitness, the certified champion and
# hall, the run's end on its first gait certified at 1 and 0.5 ms) in the free setting: Table I's
# genes and ranges, the incline (4 to 30 degrees) and the launch state evolved, as
# search_ga_free.yaml (session 20, docs/benchmarks.md "The GA on the staged fitness in Table I's
# world"). The seed and the budget come from the command line.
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
  certify_top: 8
  certify_hall: 8
  stop_certified: true
  certify_half_step: true
genes:
  slope: {evolve: true, min: 4, max: 30}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
