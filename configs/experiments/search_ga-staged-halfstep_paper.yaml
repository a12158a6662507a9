# search_ga-staged_paper.yaml (the paper's GA with the quick job's GA settings on the staged
# fitness, Table I's world from rest on 25 degrees) with the staged reward judged at two steps: a
# body with a reward lives again at 0.5 ms and keeps the smaller reward (fitness.staged_half_step),
# and a champion is certified at 1, 0.5 and 0.25 ms (certify_quarter_step). Why: most walkers that
# search certifies at 1 ms are cycles of the step grid, which its fitness paid in full. Session 24,
# docs/benchmarks.md "The staged reward at two steps". The seed and the budget come from the
# command line.
world:
  slope_deg: 25
simulation:
  max_time: 20
fitness:
  function: staged
  staged_half_step: true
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
