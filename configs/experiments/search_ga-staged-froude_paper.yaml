# search_ga-staged_paper.yaml (the paper's GA with the quick job's GA settings on the staged
# fitness, in the paper's setting: Table I's genes and ranges, a resting start on 25 degrees) with
# a Froude floor: a class step earns its whole reward only at Froude 0.01 or more, in proportion
# below (fitness.staged_froude_min, docs/search.md "The staged fitness"). Why: that GA's certified
# walkers are shuffles at Froude 0.0006 to 0.0074. Session 21, docs/benchmarks.md "A Froude floor in
# the staged fitness". The seed and the budget come from the command line.
world:
  slope_deg: 25
simulation:
  max_time: 20
fitness:
  function: staged
  staged_froude_min: 0.01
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
