# search_map-elites_free.yaml on the staged fitness instead of the cycle one, all else the same:
# MAP-Elites in the free setting: Table I's genes with the incline (4 to 30 degrees) and the launch state evolved.
# Not in the make target's batch: a measurement of whether the fitness that credits class steps on
# a stable cycle lifts the search comparison's best algorithm (docs/benchmarks.md, "MAP-Elites on the
# staged fitness (session 18)": it did not). The seed and the budget come from the command line.
world:
  slope_deg: 25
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
genes:
  slope: {evolve: true, min: 4, max: 30}
  v_ini: {evolve: true}
  omega_ini: {evolve: true}
