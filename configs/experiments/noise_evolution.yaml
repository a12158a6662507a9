# Noise in evolution (docs/search.md, "Noise in evolution"): the quick job's world and GA
# (configs/quick.yaml) with every body judged over 3 noisy lives, the mean as its fitness: build
# errors of 0.5% of each gene's range, pushes of 0.2 N s on the torso every 2 s on average, and the
# incline drawn at each step with a standard deviation of 0.1 degree. The measured 30-generation run
# (seed 4) is in docs/search.md.
world:
  slope_deg: 5
  feet: true
simulation:
  max_time: 20
body:
  arm_length_fraction: 0.5
fitness:
  function: walking
evolution:
  population: 128
  generations: 30
  seed: 4
  mutation_scale: mixed
evaluation:
  noise:
    samples: 3
    aggregate: mean
    build_error: 0.005
    push_impulse: 0.2
    push_rate: 0.5
    slope_sigma_deg: 0.1
genes:
  r_foot: {min: 0.05, max: 0.1}
  l_l1: {min: 0.25, max: 0.5}
  l_l2: {min: 0.25, max: 0.5}
  hip_len: {min: 0.05, max: 0.6}
  m_l1: {min: 0.2, max: 5}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
