# The world the reference walker (configs/genomes/reference.json) was evolved in; tests, benchmarks
# and the README's demo use it. Its search widened two gene ranges that evolution pressed against,
# and shortened the arms (they hang from the hip axis and touch the incline in a deep roll).
world:
  slope_deg: 5
  feet: true
simulation:
  max_time: 30
body:
  arm_length_fraction: 0.5
genes:
  r_foot: {min: 0.05, max: 0.3}
  l_l1: {min: 0.25, max: 0.5}
  l_l2: {min: 0.25, max: 0.5}
  hip_len: {min: 0.05, max: 0.6}
  m_l1: {min: 0.2, max: 5}
  # The walker was evolved with its launch state: these genes are its own, not the config's zeros.
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
