# A small evolution that finishes in about a minute on 2 cores: the README's main job runs it.
world:
  slope_deg: 10
simulation:
  max_time: 10
evolution:
  population: 32
  generations: 12
  seed: 1
