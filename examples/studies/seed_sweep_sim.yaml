# The seed paper's study, reproduced in simulation: CFEAR's cost functions (P2L, P2P, P2D),
# the coarse-to-fine schedule and the number of keyframes, swept over simulated urban drives
# that follow five real driven routes of Oxford, Boreas and MulRan (the simulator replays
# each route's poses, one scan per real radar frame). From the repository root, with
# ../shared beside it:
#   build/tools/cfear_study plan examples/studies/seed_sweep_sim.yaml
#   build/tools/cfear_study run examples/studies/seed_sweep_sim.yaml --jobs 2
#   build/tools/cfear_study report examples/studies/seed_sweep_sim.yaml
study: seed-sweep-sim
output: ../../results/seed-sweep-sim
max_scans: 1500  # each route's first 1500 frames (about 6 minutes of driving)
sequences:
  - dataset: sim
    take:
      - "sim-along:../../../shared/data/oxford_trajectory_gt/2019-01-10-11-46-21_radar_odometry.csv"
      - "sim-along:../../../shared/data/boreas_gt/boreas-2021-09-02-11-42_radar_poses.csv"
      - "sim-along:../../../shared/data/cfear_2024_all_p2d/boreas_cfear-3-p2d_2024-03-25_1229/job_1/gt/01.txt@boreas-2020-11-26-13-58"
      - "sim-along:../../../shared/data/cfear_2024_all_p2d/mulran_cfear-3-p2d_2024-03-25_1331/job_1/gt/01.txt@KAIST01"
      - "sim-along:../../../shared/data/cfear_2024_all_p2d/mulran_cfear-3-p2d_2024-03-25_1331/job_7/gt/01.txt@Riverside01"
# CFEAR-2 (P2L), CFEAR-3 (P2P), CFEAR-3 P2D, and P2D with the coarse-to-fine schedule
presets: [cfear-2, cfear-3, cfear-3-p2d, cfear-ctf]
grid:
  max_keyframes: [1, 4, 10]
