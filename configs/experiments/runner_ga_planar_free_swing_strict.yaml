# runner_ga_planar_free_swing.yaml with the feet's lift clearance at 2 mm instead of 5
# (simulation.lift_clearance: a foot is off the incline, and its next contact a new touchdown, only
# once it has been this high). The runners that config found bounce: their stance foot rises 3 to 4 mm
# in the flight after the main stance and lands again lightly before the other foot strikes, which
# the 5 mm clearance reads as one touch and a 2 mm one as a second landing, a skip (docs/search.md,
# "A certified runner"). So here a run's stance foot must not come back: only such runs are credited
# and certified. Experiment config for Makefile.experiments (runner-search mode
# planar-ga-free-swing-strict; seed and output folder are set there).
world:
  slope_deg: 20
  feet: true
simulation:
  max_time: 20
  lift_clearance: 0.002
body:
  planar: true
  ignore_scuffing: true
  arm_length_fraction: 0.5
fitness:
  function: staged
  target_gait: run
evolution:
  algorithm: ga
  population: 128
  # A ceiling that the budget (max_evaluations) always meets first.
  generations: 100000
  max_evaluations: 25600
  seed: 1
  mutation_scale: mixed
  restart_stall: 15
  certify_top: 8
  certify_hall: 8
  stop_certified: true
  certify_half_step: true
genes:
  r_foot: {min: 0.05, max: 0.1}
  l_l1: {min: 0.25, max: 0.5}
  l_l2: {min: 0.25, max: 0.5}
  hip_len: {min: 0.05, max: 0.6}
  m_l1: {min: 0.2, max: 5}
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 10, max: 30}
