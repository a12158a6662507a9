# The world the reference body (configs/genomes/reference.json) was tuned in. Tests, benchmarks and
# the README's demo all use it.
world:
  slope_deg: 10
simulation:
  max_time: 20
