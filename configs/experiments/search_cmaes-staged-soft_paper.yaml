# search_ga-staged-soft_paper.yaml (the paper setting, Table I, from rest on 25 degrees, contacts of
# 5e4 N/m, the staged fitness, the champion certified at 1, 0.5 and 0.25 ms, the run ended on its
# first certified walker) searched by CMA-ES with BIPOP restarts instead of the GA, on the same
# budget: the comparison on softer contacts (session 26, docs/benchmarks.md "Softer contacts in the
# paper setting"). The seed and the budget come from the command line.
world:
  slope_deg: 25
  contact_stiffness: 5.0e4
simulation:
  max_time: 20
fitness:
  function: staged
evolution:
  algorithm: cmaes
  cmaes_restarts: bipop
  generations: 1000000
  max_evaluations: 25600
  seed: 1
  certify_top: 8
  certify_hall: 8
  stop_certified: true
  certify_half_step: true
  certify_quarter_step: true
