# Search comparison (Makefile.experiments search-compare, docs/benchmarks.md "## Search comparison"):
# the portfolio (CMA-ES BIPOP for the first 4,096 bodies, then the GA of search_ga_free.yaml)
# in the free setting: Table I's genes with the incline (4 to 30 degrees) and the launch state evolved.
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
genes:
  slope: {evolve: true, min: 4, max: 30}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
