# What running settings in lockstep saves: 9 settings on the first 300 scans of the simulated
# Oxford route, once in lockstep (one task: each scan rendered once) and, with
# settings_per_task: 1, one task per setting (each renders every scan itself):
#   time build/tools/cfear_study run examples/studies/lockstep_saving.yaml --out /tmp/lockstep
#   (edit settings_per_task to 1)
#   time build/tools/cfear_study run examples/studies/lockstep_saving.yaml --out /tmp/per-job
study: lockstep-saving
max_scans: 300
settings_per_task: 0
sequences:
  - dataset: sim
    take:
      - "sim-along:../../../shared/data/oxford_trajectory_gt/2019-01-10-11-46-21_radar_odometry.csv"
presets: [cfear-3, cfear-3-p2d, cfear-ctf]
grid:
  max_keyframes: [1, 4, 10]
