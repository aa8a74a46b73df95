# The headers a user of the installed package gets: the API that docs/library.md and
# docs/pcl.md describe, and what those headers include (tests/consumer checks that no
# installed header includes one that is not installed). The rest of include/ is internal to
# the build (the solver's internals, the tools' and studies' plumbing).
set(CFEAR_CORE_HEADERS
  cfear/angles.h
  cfear/dataset_kind.h
  cfear/datasets/bag_sequence.h
  cfear/datasets/bag_writer.h
  cfear/datasets/dataset_constants.h
  cfear/datasets/ground_truth.h
  cfear/datasets/ros_messages.h
  cfear/run/input_spec.h
  cfear/datasets/scan_sequence.h
  cfear/error.h
  cfear/eval/drift_metric.h
  cfear/eval/statistics.h
  cfear/eval/trajectory_errors.h
  cfear/features/azimuth_peaks.h
  cfear/features/grid_features.h
  cfear/features/hash_grid.h
  cfear/features/k_strongest.h
  cfear/features/motion_compensation.h
  cfear/features/radar_point.h
  cfear/features/surface_feature.h
  cfear/io/scan_report_csv.h
  cfear/io/trajectory_io.h
  cfear/odometry/odometry_config.h
  cfear/odometry/radar_odometry.h
  cfear/odometry/scan_matcher.h
  cfear/odometry/scan_report.h
  cfear/polar_scan.h
  cfear/pose.h
  cfear/registration/correspondence.h
  cfear/registration/keyframe.h
  cfear/registration/keyframe_view.h
  cfear/registration/registration_params.h
  cfear/registration/scan_to_keyframes.h
  cfear/registration/slide_along.h
  cfear/registration/weak_slide.h
  cfear/sim/motion_profile.h
  cfear/sim/radar_simulator.h
  cfear/sim/sensor_preset.h
  cfear/sim/simulated_sequence.h
  cfear/sim/world.h
  cfear/study/setting.h
  cfear/study/study_file.h
  cfear/study/study_plan.h
  cfear/study/study_runner.h
  cfear/study/study_sequences.h
  cfear/timestamp.h)
set(CFEAR_PCL_HEADERS
  cfear/pcl/grid_normal_estimation.h
  cfear/pcl/hash_grid_search.h
  cfear/pcl/impl/grid_normal_estimation.hpp
  cfear/pcl/impl/hash_grid_search.hpp
  cfear/pcl/impl/point_fields.hpp
  cfear/pcl/impl/point_to_distribution_registration.hpp
  cfear/pcl/impl/radar_k_strongest.hpp
  cfear/pcl/lazy_kdtree.h
  cfear/pcl/pcd_io.h
  cfear/pcl/point_to_distribution_registration.h
  cfear/pcl/point_types.h
  cfear/pcl/polar_cloud.h
  cfear/pcl/radar_cloud.h
  cfear/pcl/radar_k_strongest.h
  cfear/pcl/surface_cloud.h)
# cfear::baselines: the matchers.
set(CFEAR_BASELINES_HEADERS
  cfear/baselines/pcl_baseline_matcher.h)
# cfear::vtk: the figures; the tick and scale rules (plot_scales.h), the match figure and the
# private X display are the tools'.
set(CFEAR_VTK_HEADERS
  cfear/render/figures.h
  cfear/render/plots.h)
