# The paper's Fig. 8: population 256 over 150 generations (38,400 bodies) on a 25 degree incline.
# Experiment config for Makefile.experiments (seed and output folder are set there). Keys: src/core/config.cpp.
world:
  slope_deg: 25
evolution:
  population: 256
  generations: 150
