# The world the 3D runner's walk (configs/genomes/runner_3d_walking.json) was found in:
# configs/experiments/versatility_runner_3d_walking.yaml without its search (docs/experiments.md):
# the runner's world (configs/runner_3d.yaml: roll and yaw free, the swing foot let through, wide
# feet that overlap), the slope from 2 degrees and walking credited.
# The slope and launch are the body's own genes.
world:
  slope_deg: 5
  feet: true
  contact_stiffness: 2.5e4
simulation:
  max_time: 20
body:
  planar: false
  ignore_scuffing: true
  arm_length_fraction: 0.5
  foot_width: 0.3
fitness:
  function: staged
  target_gait: walk
genes:
  v_ini: {evolve: true, min: 0, max: 3}
  omega_ini: {evolve: true}
  slope: {evolve: true, min: 2, max: 30}
