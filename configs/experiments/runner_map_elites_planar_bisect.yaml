# runner_map_elites_planar.yaml with a bisecting hip spring (Wisse, Schwab and van der Helm 2004):
# the torso, its centre 0.15 m above the hip axis, held at the legs' mean angle by 30 N m/rad
# (about Table I's strongest hip spring, 0.5 N m/degree) and 0.3 N m s/rad. Session 14's test of
# the hypothesis that nothing restores the legs' common pitch (docs/search.md, "The swing foot let
# through, and a bisecting hip spring"). The certificate is at both time steps, as that config's;
# the orbit analysis keeps the torso's angle and rate as coordinates (docs/analysis.md, "A torso
# with a pitch of its own").
# Experiment config for Makefile.experiments (mode planar-me-bisect; seed and output folder are set
# there).
world:
  slope_deg: 20
  feet: true
simulation:
  max_time: 20
body:
  planar: true
  torso_spring_stiffness: 30
  torso_spring_damping: 0.3
  torso_height: 0.15
  arm_length_fraction: 0.5
fitness:
  function: staged
  target_gait: run
evolution:
  algorithm: map_elites
  population: 64
  generations: 1000000
  max_evaluations: 25600
  seed: 1
  certify_top: 8
  certify_hall: 8
  stop_certified: true
  certify_half_step: true
  map_elites: {descriptor_x: flight_strides, x_min: 0, x_max: 1, x_bins: 10, descriptor_y: double_support_fraction, y_min: 0, y_max: 0.5, y_bins: 10}
genes:
  r_foot: {min: 0.05, max: 0.1}
  l_l1: {min: 0.25, max: 0.5}
  l_l2: {min: 0.25, max: 0.5}
  hip_len: {min: 0.05, max: 0.6}
  m_l1: {min: 0.2, max: 5}
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 10, max: 30}
