# search_ga-staged-quarter_paper.yaml (the paper's GA with the quick job's GA settings on the staged
# fitness, Table I's world from rest on 25 degrees, a champion certified at 1, 0.5 and 0.25 ms)
# with the quick job's gene ranges for the feet, legs, hip and upper leg mass (configs/quick.yaml:
# r_foot from 0.05 m, legs from 0.25 m, hip_len to 0.6 m, m_l1 to 5 kg). Why: Table I's world
# gives orbits of the step grid where the quick job's gives orbits of the body, and the ranges
# are one of the differences the paper setting may change (the slope and the resting start it may
# not). Session 25, docs/benchmarks.md "The walker's ranges in the paper setting". The seed and
# the budget come from the command line.
world:
  slope_deg: 25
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
  r_foot: {min: 0.05, max: 0.1}
  l_l1: {min: 0.25, max: 0.5}
  l_l2: {min: 0.25, max: 0.5}
  hip_len: {min: 0.05, max: 0.6}
  m_l1: {min: 0.2, max: 5}
