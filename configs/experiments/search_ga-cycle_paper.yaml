# An ablation of search_ga-staged_paper.yaml (session 20, docs/benchmarks.md "The GA on the staged
# fitness in Table I's world"): the same GA, settings and certificate in the paper's setting, on the
# `cycle` fitness (eq. 1 times the limit-cycle reward, the search comparison's) instead of `staged`,
# to tell the fitness's part from the GA settings'. The seed and the budget come from the command line.
world:
  slope_deg: 25
simulation:
  max_time: 20
fitness:
  function: cycle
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
