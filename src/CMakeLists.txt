# cfear::core: the radar core. No PCL in its interface, its headers or its sources; OpenCV
# (PNG), zlib (the PNG chunk check) and libdeflate (the PNG image data) are private.
find_package(ZLIB REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Threads REQUIRED)

add_library(cfear_core
  pose.cpp
  polar_scan.cpp
  io/atomic_file.cpp
  io/input_file.cpp
  io/staged_folder.cpp
  io/text_fields.cpp
  io/trajectory_io.cpp
  io/scan_report_csv.cpp
  io/surface_pcd_stream.cpp
  io/pcd_file_check.cpp
  io/cartesian_image.cpp
  datasets/navtech_png.cpp
  datasets/png_file.cpp
  datasets/oxford_ground_truth.cpp
  datasets/boreas_ground_truth.cpp
  datasets/mulran_ground_truth.cpp
  datasets/mulran_scan.cpp
  datasets/scan_sequence.cpp
  datasets/scan_prefetcher.cpp
  datasets/oxford_sequence.cpp
  datasets/boreas_sequence.cpp
  datasets/mulran_sequence.cpp
  datasets/radiate_sequence.cpp
  datasets/input_spec.cpp
  features/azimuth_peaks.cpp
  features/k_strongest.cpp
  features/motion_compensation.cpp
  features/hash_grid.cpp
  features/surface_feature.cpp
  features/grid_features.cpp
  registration/registration_params.cpp
  registration/correspondence_weight.cpp
  registration/schedule.cpp
  registration/slide_along.cpp
  registration/weak_slide.cpp
  registration/keyframe_view.cpp
  registration/keyframe.cpp
  registration/association.cpp
  registration/linear_system.cpp
  registration/levenberg_marquardt.cpp
  registration/convergence.cpp
  registration/covariance.cpp
  registration/degeneracy.cpp
  registration/scan_to_keyframes.cpp
  odometry/odometry_config.cpp
  odometry/config_text.cpp
  odometry/cfear_matcher.cpp
  odometry/radar_odometry.cpp
  odometry/scan_report.cpp
  odometry/lockstep.cpp
  odometry/run_results.cpp
  eval/relative_poses.cpp
  eval/drift_metric.cpp
  eval/evaluation_input.cpp
  eval/trajectory_errors.cpp
  eval/trajectory_pairing.cpp
  eval/run_results_folder.cpp
  eval/sequence_ground_truth.cpp
  eval/sequence_pairing.cpp
  eval/evaluation_plan.cpp
  eval/pair_accuracy.cpp
  eval/statistics.cpp
  sim/motion_profile.cpp
  sim/route_profile.cpp
  sim/path_index.cpp
  sim/world.cpp
  sim/world_builder.cpp
  sim/sensor_preset.cpp
  sim/radar_simulator.cpp
  sim/simulated_sequence.cpp
  sim/sequence_writer.cpp
  sim/realism_stats.cpp
)
add_library(cfear::core ALIAS cfear_core)
set_target_properties(cfear_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(cfear_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# libdeflate inflates the scan PNGs (Debian's libdeflate-dev); by name, so that a static
# build's exported link line says -ldeflate and no path of this machine.
find_path(CFEAR_LIBDEFLATE_INCLUDE libdeflate.h REQUIRED)
find_library(CFEAR_LIBDEFLATE deflate REQUIRED)
target_link_libraries(cfear_core
  PUBLIC Eigen3::Eigen
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs ZLIB::ZLIB Threads::Threads deflate)
target_compile_options(cfear_core PRIVATE ${CFEAR_WARNINGS})
install(TARGETS cfear_core EXPORT cfearTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_subdirectory(study)
if(CFEAR_BUILD_RENDER)
  add_subdirectory(render)
endif()
