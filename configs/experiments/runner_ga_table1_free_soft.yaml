# runner_ga_table1_free.yaml (the GA on the staged fitness crediting runners only, Table I's genes and
# ranges, the slope of 4 to 30 degrees and the launch, up to 3 m/s, evolved) on contacts four times
# softer (world.contact_stiffness 5e4 N/m against 2e5), which gave the walkers of the paper setting
# orbits of the body (docs/benchmarks.md, "Softer contacts in the paper setting (session 25)"): asked
# whether they give the 3D body a running orbit too. Session 26.
world:
  slope_deg: 25
  contact_stiffness: 5.0e4
simulation:
  max_time: 20
fitness:
  function: staged
  target_gait: run
evolution:
  algorithm: ga
  population: 128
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
  slope: {evolve: true, min: 4, max: 30}
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
