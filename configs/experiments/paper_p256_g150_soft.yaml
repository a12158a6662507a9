# The paper's Fig. 8 experiment as configs/experiments/paper_p256_g150.yaml (population 256 over 150
# generations, 38,400 bodies, 25 degrees from rest, Table I's genes and ranges, the paper's GA and
# eq. 1) with contacts four times softer (world.contact_stiffness 5e4 N/m against 2e5), the one
# change under which the comparison's GA certifies walkers at 1, 0.5 and 0.25 ms in this setting
# (docs/benchmarks.md, "Softer contacts in the paper setting"). Added, without a say in the search:
# the run's end certifies its fittest and its hall of walkers at the three steps, so the champion
# is a certified gait when the run holds one. Session 25, docs/reports.md "The paper's experiments
# with softer contacts". Seed and output folder from the command line.
world:
  slope_deg: 25
  contact_stiffness: 5.0e4
evolution:
  population: 256
  generations: 150
  certify_top: 8
  certify_hall: 8
  certify_half_step: true
  certify_quarter_step: true
