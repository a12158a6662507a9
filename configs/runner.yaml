# The world the runner (configs/genomes/runner.json) was evolved in.
# slope_deg is the body's evolved slope gene, to 17 digits.
world:
  slope_deg: 16.846988631051637
simulation:
  max_time: 20
