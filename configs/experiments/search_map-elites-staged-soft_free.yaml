# search_map-elites-staged-soft_paper.yaml (MAP-Elites over duty factor against Froude number, contacts
# of 5e4 N/m, the staged fitness, the champion certified at 1, 0.5 and 0.25 ms, the run ended on its
# first certified walker) in the free setting: the slope, 4 to 30 degrees, and the launch state
# evolved, as search_ga-staged-soft_free.yaml (session 26, docs/benchmarks.md "Softer contacts in
# the paper setting"). The seed and the budget come from the command line.
world:
  slope_deg: 25
  contact_stiffness: 5.0e4
simulation:
  max_time: 20
fitness:
  function: staged
evolution:
  algorithm: map_elites
  population: 64
  generations: 1000000
  # Walking to running: the left foot's duty factor (above 0.5 walks, below runs) against the Froude number.
  map_elites: {descriptor_x: duty_factor_left, x_min: 0, x_max: 1, x_bins: 20, descriptor_y: froude, y_min: 0, y_max: 1, y_bins: 20}
  max_evaluations: 25600
  seed: 1
  certify_top: 8
  certify_hall: 8
  stop_certified: true
  certify_half_step: true
  certify_quarter_step: true
genes:
  slope: {evolve: true, min: 4, max: 30}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
