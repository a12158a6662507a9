# search_ga-staged-softer-ceiling_free.yaml in the paper's setting: the paper's GA with the quick
# job's GA settings on the staged fitness with eq. 1 paying for no more speed than Froude 0.01's,
# Table I's world from rest on 25 degrees, contacts of 2.5e4 N/m, a champion certified at 1, 0.5
# and 0.25 ms. The search comparison's ga-staged-softer-ceiling variant (Makefile.experiments).
# Session 27, docs/benchmarks.md "Softer contacts in the paper setting". The seed and the budget
# come from the command line.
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
