# The seed paper's study, reproduced in simulation: CFEAR's cost functions (P2L, P2D), the
# coarse-to-fine schedule, and the number of keyframes, swept over simulated drives that
# follow real driven routes. Run from the repository root with ../shared beside it:
#   build/tools/cfear_study run examples/studies/seed_sweep_sim.yaml --jobs 2
#   build/tools/cfear_study report examples/studies/seed_sweep_sim.yaml
study: seed-sweep-sim
output: ../../results/seed-sweep-sim
max_scans: 1500          # each route's first 1500 scans (6 minutes of driving at 4 Hz)
sequences:
  - dataset: sim
    take:
      # Oxford 2019-01-10-11-46-21 (9 km through Oxford)
      - "sim-along:../../../shared/data/oxford_trajectory_gt/2019-01-10-11-46-21_radar_odometry.csv"
presets: [cfear-3, cfear-3-p2d, cfear-ctf]   # P2L; P2D; P2D with the coarse-to-fine schedule
grid:
  max_keyframes: [1, 4, 10]
