# The paper's setting (25 degree incline, resting start, Table I's genes) for one generation of 1,024
# random bodies: what a search starts from (docs/reports.md, "The paper's experiments"). The
# variants measured there each change one key: body.arm_length_fraction 0, body.planar true,
# world.slope_deg 5 or 10, the launch evolved (genes v_ini and omega_ini: {evolve: true}), or
# configs/quick.yaml's ranges for r_foot, l_l1, l_l2, hip_len and m_l1.
world:
  slope_deg: 25
evolution:
  population: 1024
  generations: 1
