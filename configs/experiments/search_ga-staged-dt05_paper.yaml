# search_ga-staged_paper.yaml (the paper's GA with the quick job's GA settings on the staged
# fitness, Table I's world from rest on 25 degrees) searched at half the time step, 0.5 ms, and so
# certified at 0.5 and 0.25 ms. Why: the walkers that search certifies at 1 ms mostly fail at 0.5
# ms (they stand, or keep to no cycle), so is it the step the search runs at? Session 23,
# docs/benchmarks.md "A steeper Froude share, and the certificates at a quarter of the step".
# The seed and the budget come from the command line.
world:
  slope_deg: 25
  time_step: 0.0005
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
