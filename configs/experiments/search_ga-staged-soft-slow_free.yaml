# search_ga-staged-soft_free.yaml (the paper's GA on the staged fitness, Table I's genes and ranges,
# contacts of 5e4 N/m, the incline of 4 to 30 degrees and the launch state evolved, the champion
# certified at 1, 0.5 and 0.25 ms) with the launch speed kept below 0.5 m/s (against 1.5). Why: in
# that search the seeds that certify no walker end on bodies launched at 1.35 to 1.5 m/s that turn
# over or fall within 4.2 s, and its certified walkers were launched at 0.11 to 0.29 m/s
# (docs/benchmarks.md, "Softer contacts in the paper setting"). Session 27. The seed and the budget
# come from the command line.
world:
  slope_deg: 25
  contact_stiffness: 5.0e4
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
  certify_quarter_step: true
genes:
  slope: {evolve: true, min: 4, max: 30}
  v_ini: {evolve: true, min: 0, max: 0.5}
  omega_ini: {evolve: true}
