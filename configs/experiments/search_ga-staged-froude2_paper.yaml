# search_ga-staged-froude_paper.yaml (the paper's GA with the quick job's GA settings on the staged
# fitness with a Froude floor of 0.01, in the paper's setting) with the share squared: a class step
# at Froude Fr below 0.01 earns (Fr / 0.01)^2 of its reward, not Fr / 0.01
# (fitness.staged_froude_power). Why: under the proportional share the certified walkers stayed
# shuffles at Froude 0.0007 to 0.004 (session 21). Session 23, docs/benchmarks.md "A steeper Froude
# share". The seed and the budget come from the command line.
world:
  slope_deg: 25
simulation:
  max_time: 20
fitness:
  function: staged
  staged_froude_min: 0.01
  staged_froude_power: 2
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
