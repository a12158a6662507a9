# search_ga-staged-quarter_paper.yaml (the paper's GA with the quick job's GA settings on the staged
# fitness, Table I's world from rest on 25 degrees, a champion certified at 1, 0.5 and 0.25 ms)
# with the quick job's arms, half the upper leg's length (body.arm_length_fraction 0.5 against
# 0.8; the paper gives no length). Why: Table I's world gives orbits of the step grid where the
# quick job's world gives orbits of the body, and of the differences between the two the arms are
# one the paper setting leaves open. Session 25, docs/benchmarks.md "The walker's ranges in the
# paper setting". The seed and the budget come from the command line.
world:
  slope_deg: 25
simulation:
  max_time: 20
body:
  arm_length_fraction: 0.5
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
