# Feet against no feet (Section VI.A: the paper's spherical feet hindered walking): feet off, 25 degrees, population 64 over 100 generations.
# Experiment config for Makefile.experiments (seed and output folder are set there). Keys: src/core/config.cpp.
world:
  slope_deg: 25
  feet: false
evolution:
  population: 64
  generations: 100
