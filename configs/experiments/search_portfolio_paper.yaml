# Search comparison (Makefile.experiments search-compare, docs/benchmarks.md "## Search comparison"):
# the portfolio (CMA-ES BIPOP for the first 4,096 bodies, then the GA of search_ga_paper.yaml)
# in the paper's setting: Table I's genes, a resting start, the 25 degree incline.
# The seed and the budget (evolution.max_evaluations) come from the make target; generations is only
# a ceiling the budget always meets first. The same fitness for every algorithm: eq. 1 times the
# limit-cycle reward ("cycle"), which is eq. 1 until a body has touchdowns enough to judge a cycle.
world:
  slope_deg: 25
simulation:
  max_time: 20
fitness:
  function: cycle
evolution:
  algorithm: portfolio
  portfolio_cmaes_bodies: 4096
  cmaes_restarts: bipop
  population: 64
  generations: 1000000
