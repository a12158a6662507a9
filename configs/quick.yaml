# A small evolution, about a minute on 2 cores: the README's main job (scripts/demo) runs it.
# The incline and the launch state evolve with the body: searches that may choose them find steps
# far more often than the paper's fixed incline and resting start.
world:
  slope_deg: 15
simulation:
  max_time: 10
evolution:
  population: 64
  generations: 30
  seed: 1
  mutation_scale: mixed
genes:
  slope: {evolve: true, min: 4, max: 30}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
