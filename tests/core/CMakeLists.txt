# The radar core alone: no PCL on these tests' include path either.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
foreach(test test_pose test_trajectory_io test_ground_truth test_polar_scan test_dataset_readers
        test_drift_metric test_simulator test_k_strongest test_motion_compensation test_registration
        test_png_decoder test_timestamps test_staged_folder test_route_profile
        test_radiate_reader test_association_memory test_motorway_scene
        test_slide_along test_azimuth_peaks test_keyframe test_hash_grid)
  cfear_test(${test} cfear_core opencv_core opencv_imgcodecs)
endforeach()
find_package(ZLIB REQUIRED)
foreach(test test_png_decoder test_timestamps)  # tests/png_builder.h deflates
  target_link_libraries(${test} PRIVATE ZLIB::ZLIB)
endforeach()
# ROS bags (cfear/datasets/bag_sequence.h, bag_writer.h, ros_messages.h); the CDR test builds
# its own .db3 contents with SQLite.
foreach(test test_ros_bag_messages test_ros_bag_formats test_ros_bag_cdr test_ros_bag_sensors)
  cfear_test(${test} cfear_core)
endforeach()
find_package(SQLite3 REQUIRED)
target_link_libraries(test_ros_bag_cdr PRIVATE SQLite::SQLite3)
