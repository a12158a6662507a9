# The paper's Fig. 9 experiment (population 32 over 1200 generations, 38,400 bodies, 25 degrees, a
# resting start, Table I's genes and ranges, the paper's GA: value mutation, no restarts) with the
# fitness changed: the staged fitness (eq. 1 times 1 + class steps x the reward for a stable cycle)
# instead of eq. 1. Added, without a say in the search: the run's end certifies its fittest and its
# hall of walkers (at 1 and 0.5 ms), so the champion is a certified gait when the run holds one.
# Session 21, docs/reports.md "The paper's experiments on the staged fitness". Seed and output
# folder from the command line.
world:
  slope_deg: 25
fitness:
  function: staged
evolution:
  population: 32
  generations: 1200
  certify_top: 8
  certify_hall: 8
  certify_half_step: true
