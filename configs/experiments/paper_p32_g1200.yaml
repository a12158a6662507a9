# The paper's Fig. 9: population 32 over 1200 generations (38,400 bodies, as Fig. 8) on a 25 degree incline.
# Experiment config for Makefile.experiments (seed and output folder are set there). Keys: src/core/config.cpp.
world:
  slope_deg: 25
evolution:
  population: 32
  generations: 1200
