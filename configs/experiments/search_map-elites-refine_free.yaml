# search_map-elites_free.yaml with the launch refinement (evolution.refine_launch, docs/search.md "Refining the
# launch"): BOBYQA on the launch genes of the 4 fittest qualifying bodies of each batch of 64, 12
# objective evaluations each; all else the same. The seed and the budget come from the command line.
world:
  slope_deg: 25
simulation:
  max_time: 20
fitness:
  function: cycle
evolution:
  algorithm: map_elites
  population: 64
  generations: 1000000
  refine_launch: true
  refine_top: 4
  refine_evaluations: 12
  # Walking to running: the left foot's duty factor (above 0.5 walks, below runs) against the Froude number.
  map_elites: {descriptor_x: duty_factor_left, x_min: 0, x_max: 1, x_bins: 20, descriptor_y: froude, y_min: 0, y_max: 1, y_bins: 20}
genes:
  slope: {evolve: true, min: 4, max: 30}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
