# The GoogleTest suite, by layer: core/ (cfear::core alone), pcl/ (cfear::pcl and
# cfear::baselines), odometry/ (the pipeline), tools/ (the programs end to end, built only with
# the tools), and the install consumer.
find_package(GTest REQUIRED)
include(GoogleTest)

# Real data from ../shared/data beside the project; tests skip with a message when absent.
get_filename_component(CFEAR_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

# cfear_test(name LIBRARY...): tests/<layer>/<name>.cpp linked with the given libraries.
function(cfear_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${CFEAR_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    CFEAR_SHARED_DATA_DIR="${CFEAR_SHARED_DATA_DIR}"
    CFEAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
endfunction()

add_subdirectory(core)
add_subdirectory(odometry)
add_subdirectory(study)
if(CFEAR_BUILD_PCL)
  add_subdirectory(pcl)
endif()
if(CFEAR_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

# A downstream project that find_package(cfear)s the installed tree, copied to another
# prefix, proves the package exports and is relocatable.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
    -DSANITIZE=${CFEAR_SANITIZE} -DWITH_PCL=${CFEAR_BUILD_PCL}
    -DDATA_DIR=${CFEAR_SHARED_DATA_DIR}
    "-DPYTHON=$<$<BOOL:${CFEAR_PYTHON}>:${Python3_EXECUTABLE}>"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)
