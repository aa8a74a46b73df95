find_package(GTest REQUIRED)
include(GoogleTest)

# Real data from ../shared/data beside the project; tests skip with a message when absent.
get_filename_component(CFEAR_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

function(cfear_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE cfear GTest::gtest_main opencv_core opencv_imgcodecs)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${CFEAR_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    CFEAR_SHARED_DATA_DIR="${CFEAR_SHARED_DATA_DIR}"
    CFEAR_TOOLS_DIR="$<TARGET_FILE_DIR:cfear_convert>"
    CFEAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
endfunction()

cfear_test(test_trajectory_io)
cfear_test(test_ground_truth)
cfear_test(test_polar_scan)
cfear_test(test_dataset_readers)
cfear_test(test_k_strongest)
cfear_test(test_bad_input)
cfear_test(test_convert_tool)
cfear_test(test_simulator)
cfear_test(test_simulate_tool)
cfear_test(test_grid_normal_estimation)
cfear_test(test_registration)
cfear_test(test_odometry)
cfear_test(test_drift_metric)
cfear_test(test_hash_grid_search)
cfear_test(test_odometry_tool)
cfear_test(test_eval_tool)
cfear_test(test_render_tool)
add_dependencies(test_convert_tool cfear_convert)
add_dependencies(test_bad_input cfear_convert)
add_dependencies(test_simulate_tool cfear_simulate)
add_dependencies(test_odometry_tool cfear_odometry)
add_dependencies(test_eval_tool cfear_eval)
add_dependencies(test_render_tool cfear_render cfear_odometry)

# A tiny project that find_package(cfear)s the installed tree proves the package exports.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
    -DSANITIZE=${CFEAR_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)
cfear_test(test_pcl_baselines)
cfear_test(test_compare_tool)
add_dependencies(test_compare_tool cfear_compare cfear_odometry)
target_link_libraries(test_pcl_baselines PRIVATE cfear_baselines)
