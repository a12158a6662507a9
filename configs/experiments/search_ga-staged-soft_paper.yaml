# search_ga-staged-quarter_paper.yaml (the paper's GA with the quick job's GA settings on the staged
# fitness, Table I's world from rest on 25 degrees, a champion certified at 1, 0.5 and 0.25 ms)
# with contacts four times softer (world.contact_stiffness 5e4 N/m against 2e5: a 1 kg foot's
# contact period 28 ms against 14, so more physics steps resolve each touchdown). Why: Table I's
# world gives orbits of the step grid, and the contact model is pdw's own, not the paper's (which
# gives none). Session 25, docs/benchmarks.md "Softer contacts in the paper setting". The seed
# and the budget come from the command line.
world:
  slope_deg: 25
  contact_stiffness: 5.0e4
simulation:
  max_time: 20
fitness:
  function: staged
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
  certify_quarter_step: true
