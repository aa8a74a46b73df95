# cfear::core: the radar core, in layers. No PCL in its interfaces, headers or sources.
find_package(ZLIB REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Threads REQUIRED)

# The layers, bottom up; each is a library, and each links only the layers below it, so a
# source that reaches up or across does not link (shared libraries are linked with
# --no-undefined), and tests/layers checks that no file includes a header from a layer its
# library does not link (cfear_layer below records the folders of each).
#   cfear::odometry  the method: pose, polar scan, features, registration, the pipeline and its
#                    configuration. Eigen only.
#   cfear::data      reading and writing: io/ (files, trajectories, configuration files, PCD
#                    checks) and datasets/ (the four dataset layouts). OpenCV, zlib and
#                    libdeflate are private.
#   cfear::sim       the simulator (over data: it writes dataset folders).
#   cfear::eval      drift and trajectory errors against ground truth (over data).
#   cfear::run       a run of the odometry over an input: what to open (a folder or a
#                    simulated drive), the lockstep runner and the results folder.
#   cfear::core      all five, the name earlier releases had.

# cfear_core_layer(target alias folder... SOURCES file...): one layer's library, named
# libcfear_<alias> (the tools take the plain names), installed and exported as cfear::<alias>.
function(cfear_core_layer target alias)
  cmake_parse_arguments(LAYER "" "" "FOLDERS;SOURCES" ${ARGN})
  add_library(${target} ${LAYER_SOURCES})
  add_library(cfear::${alias} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${alias} OUTPUT_NAME cfear_${alias}
    POSITION_INDEPENDENT_CODE ON
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE ${CFEAR_WARNINGS})
  cfear_no_undefined(${target})
  cfear_layer(${target} ${LAYER_FOLDERS})
  install(TARGETS ${target} EXPORT cfearTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

cfear_core_layer(cfear_method odometry FOLDERS . features registration odometry SOURCES
  pose.cpp
  polar_scan.cpp
  dataset_kind.cpp
  text_fields.cpp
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
  odometry/scan_report.cpp)
target_link_libraries(cfear_method PUBLIC Eigen3::Eigen)

# libdeflate inflates the scan PNGs (Debian's libdeflate-dev); by name, so that a static
# build's exported link line says -ldeflate and no path of this machine.
find_path(CFEAR_LIBDEFLATE_INCLUDE libdeflate.h REQUIRED)
find_library(CFEAR_LIBDEFLATE deflate REQUIRED)
cfear_core_layer(cfear_data data FOLDERS io datasets SOURCES
  io/atomic_file.cpp
  io/input_file.cpp
  io/staged_folder.cpp
  text_fields.cpp
  io/text_lines.cpp
  io/trajectory_io.cpp
  io/config_file.cpp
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
  datasets/radiate_sequence.cpp)
target_link_libraries(cfear_data PUBLIC cfear_method
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs ZLIB::ZLIB Threads::Threads deflate)

cfear_core_layer(cfear_sim sim FOLDERS sim SOURCES
  sim/motion_profile.cpp
  sim/route_profile.cpp
  sim/path_index.cpp
  sim/world.cpp
  sim/world_builder.cpp
  sim/sensor_preset.cpp
  sim/radar_simulator.cpp
  sim/simulated_sequence.cpp
  sim/sequence_writer.cpp
  sim/realism_stats.cpp)
target_link_libraries(cfear_sim PUBLIC cfear_data PRIVATE opencv_core opencv_imgcodecs)

cfear_core_layer(cfear_evaluation eval FOLDERS eval SOURCES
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
  eval/statistics.cpp)
target_link_libraries(cfear_evaluation PUBLIC cfear_data)

cfear_core_layer(cfear_run run FOLDERS run SOURCES
  run/input_spec.cpp
  run/lockstep.cpp
  run/run_results.cpp)
target_link_libraries(cfear_run PUBLIC cfear_sim cfear_evaluation PRIVATE Threads::Threads)

add_library(cfear_core INTERFACE)
add_library(cfear::core ALIAS cfear_core)
set_target_properties(cfear_core PROPERTIES EXPORT_NAME core)
target_link_libraries(cfear_core INTERFACE cfear_run)
install(TARGETS cfear_core EXPORT cfearTargets)

# ---- ROS bags, in cfear::data (include/cfear/datasets/{ros_messages,bag_sequence,bag_writer}.h): ROS 2 .db3
# through SQLite (private), ROS 1 .bag through Debian's rosbag_storage when it is found (else
# ros1_bag_missing.cpp refuses every .bag, saying why). One block, to move as a whole. ----
find_package(SQLite3 REQUIRED)
target_sources(cfear_data PRIVATE
  datasets/ros_messages.cpp
  datasets/cdr.cpp
  datasets/bag_sequence.cpp
  datasets/bag_writer.cpp
  datasets/ros2_bag.cpp)
target_link_libraries(cfear_data PRIVATE SQLite::SQLite3)
# rosbag/bag.h includes pluginlib, which Debian installs one folder deeper (ROS 2 style), and
# through it class_loader, rcpputils, rcutils and ament_index_cpp.
set(CFEAR_ROS1_HEADERS rosbag/bag.h sensor_msgs/Image.h nav_msgs/Odometry.h tf2_msgs/TFMessage.h
    pluginlib/class_loader.hpp class_loader/class_loader.hpp rcpputils/shared_library.hpp
    rcutils/types.h ament_index_cpp/get_resource.hpp)
option(CFEAR_ROS1_BAGS "Read and write ROS 1 bags when Debian's rosbag_storage is found" ON)
set(CFEAR_ROS1_LIBS rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
cfear_find_ros1(CFEAR_ROS1 CFEAR_ROS1_BAGS HEADERS ${CFEAR_ROS1_HEADERS} LIBS ${CFEAR_ROS1_LIBS})
if(CFEAR_ROS1_MISSING)
  message(STATUS "cfear: no ROS 1 bag support (not found or off: ${CFEAR_ROS1_MISSING}; "
                 "tools/install_deps.sh --ros installs librosbag-storage-dev and the messages)")
  target_sources(cfear_data PRIVATE datasets/ros1_bag_missing.cpp)
else()
  # A source property is not filtered like target include folders: -I/usr/include would break
  # the C++ library's #include_next <stdlib.h>.
  list(REMOVE_ITEM CFEAR_ROS1_INCLUDES ${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES})
  target_sources(cfear_data PRIVATE datasets/ros1_bag.cpp)
  # Only the one file that includes ROS sees its include folders.
  set_source_files_properties(datasets/ros1_bag.cpp PROPERTIES
    INCLUDE_DIRECTORIES "${CFEAR_ROS1_INCLUDES}")
  # By name, as libdeflate: a static build's exported link line then names no path here.
  target_link_libraries(cfear_data PRIVATE ${CFEAR_ROS1_LIBS})
endif()
# ---- end of the ROS bags block ----

add_subdirectory(study)
if(CFEAR_BUILD_RENDER)
  add_subdirectory(render)
endif()
