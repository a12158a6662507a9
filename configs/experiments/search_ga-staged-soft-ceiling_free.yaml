# search_ga-staged-soft_free.yaml (the paper's GA on the staged fitness, Table I's genes and ranges,
# contacts of 5e4 N/m, the incline of 4 to 30 degrees and the launch state evolved, the champion
# certified at 1, 0.5 and 0.25 ms) with a ceiling on the speed eq. 1 pays for,
# fitness.staged_froude_max 0.01: its seeds that certify no walker end on skips and hops at Froude
# 0.15 to 1.5 whose distance wins eq. 1 (docs/benchmarks.md, "Softer contacts in the paper
# setting"). Session 27. The seed and the budget come from the command line.
world:
  slope_deg: 25
  contact_stiffness: 5.0e4
simulation:
  max_time: 20
fitness:
  function: staged
  staged_froude_max: 0.01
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
