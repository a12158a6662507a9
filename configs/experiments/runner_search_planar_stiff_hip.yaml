# runner_search_planar.yaml with a hip spring up to 3 N m/degree (Table I: 0.5). A running stride is
# short (0.3 to 0.5 s), so the swing leg must swing forward within one stance and flight: a leg of
# ~0.25 kg m^2 about the hip needs ~1.5 N m/degree for a 3 Hz swing, three times Table I's top;
# gravity alone swings it at ~0.8 Hz. McGeer's passive runner (1989: telescoping spring legs, a
# torsional hip spring) and Owaki et al.'s 2D passive-dynamic-running biped (2011, IEEE T-RO 27(1),
# elastic elements in the hip joints and the stance legs) both rely on the hip spring.
# Experiment config for Makefile.experiments (seed and output folder are set there).
world:
  slope_deg: 20
  feet: true
simulation:
  max_time: 20
body:
  planar: true
  arm_length_fraction: 0.5
fitness:
  function: staged
  target_gait: run
evolution:
  algorithm: portfolio
  portfolio_cmaes_bodies: 4096
  cmaes_sigma0: 0.3
  cmaes_restarts: bipop
  population: 128
  generations: 100000
  max_evaluations: 25600
  seed: 1
  mutation_scale: mixed
  restart_stall: 15
  certify_top: 8
  certify_hall: 8
  stop_certified: true
genes:
  r_foot: {min: 0.05, max: 0.1}
  l_l1: {min: 0.25, max: 0.5}
  l_l2: {min: 0.25, max: 0.5}
  hip_len: {min: 0.05, max: 0.6}
  m_l1: {min: 0.2, max: 5}
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 10, max: 30}
  kappa_hip: {min: 0, max: 3}
