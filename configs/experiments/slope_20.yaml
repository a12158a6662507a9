# Slope sweep (Section VI.B: 4 to 30 degrees, best near 25): incline 20 degrees, population 64 over 100 generations.
# Experiment config for Makefile.experiments (seed and output folder are set there). Keys: src/core/config.cpp.
world:
  slope_deg: 20
evolution:
  population: 64
  generations: 100
