# The paper's proposed next step (Section IV, end): keep an evolved body and evolve only its start
# state and the incline, with the fitness swapped, to find a body that both walks and runs. Here the
# reference walker's body (configs/genomes/reference.json) is fixed and evolution looks for a running
# start (eq. 1 times eq. 2, Fr0 = 1) for it. Generated from that genome; regenerate if it changes.
world: {slope_deg: 5, feet: true}
simulation: {max_time: 30}
body: {arm_length_fraction: 0.5}
fitness: {function: running, froude_target: 1.0}
evolution: {population: 64, generations: 60, mutation_scale: mixed}
genes:
  C_hip: {fixed: 0.009762844846503981}
  WH_torso: {fixed: 0.08358973491454924}
  c_leg: {fixed: 144.05888977595555}
  foot_x: {fixed: 0.1010368002363211}
  h_foot: {fixed: -0.0824803831240247}
  hip_len: {fixed: 0.4158707049931287}
  k_leg: {fixed: 20000.0}
  kappa_hip: {fixed: 0.16425024288805173}
  l_l1: {fixed: 0.37958882080249123}
  l_l2: {fixed: 0.34437882895866234}
  m_foot: {fixed: 0.30340696084379976}
  m_h: {fixed: 5.487280129437511}
  m_l1: {fixed: 1.6843916379489872}
  m_l2: {fixed: 0.8533929531690195}
  r_foot: {fixed: 0.09849994555690474}
  r_l1: {fixed: 0.02181663033999555}
  r_l2: {fixed: 0.016999634900535507}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 4, max: 30}
