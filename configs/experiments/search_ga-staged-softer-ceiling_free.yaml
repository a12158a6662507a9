# search_ga-staged-soft-ceiling_free.yaml (the paper's GA on the staged fitness with eq. 1 paying
# for no more speed than Froude 0.01's, Table I's genes and ranges, the incline of 4 to 30 degrees
# and the launch state evolved, the champion certified at 1, 0.5 and 0.25 ms) on contacts softer
# still, 2.5e4 N/m against 5e4, the stiffness at which the paper setting's GA certified a walker on
# 5 of 5 seeds. Session 27: a walker certified at three steps on 4 of seeds 1 to 5 (the free
# setting's first 4 of 5) and 2 of seeds 6 to 10 (docs/benchmarks.md, "Softer contacts in the paper
# setting"). The seed and the budget come from the command line.
world:
  slope_deg: 25
  contact_stiffness: 2.5e4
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
