# The world the reference body (configs/genomes/reference.json) was evolved in. Tests, benchmarks
# and the README's demo use it. slope_deg is the body's evolved slope gene, to 17 digits.
world:
  slope_deg: 16.846988631051637
simulation:
  max_time: 20
