# Running: eq. 1 times eq. 2 (Froude target 0.5), 25 degrees, population 128 over 100 generations.
# Experiment config for Makefile.experiments (seed and output folder are set there). Keys: src/core/config.cpp.
world:
  slope_deg: 25
fitness:
  function: running
  froude_target: 0.5
evolution:
  population: 128
  generations: 100
