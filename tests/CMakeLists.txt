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
if(CFEAR_BUILD_RENDER)
  add_subdirectory(render)
endif()
if(CFEAR_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

# The README as a front door (tests/docs/test_readme.py): every relative link and heading
# anchor of README.md and docs/ resolves; the README's quick starts run as written in a scratch
# root (build -> this build, ../shared/data -> the shared data; skipped, saying so, without
# it), and its PCL snippet is examples/pcl_drop_in.cpp's lines word for word.
if(Python3_EXECUTABLE)
  set(readme_python ${Python3_EXECUTABLE})
else()
  find_program(readme_python NAMES python3 REQUIRED)
endif()
add_test(NAME readme_links
  COMMAND ${readme_python} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_readme.py links
    --source ${PROJECT_SOURCE_DIR})
if(CFEAR_BUILD_TOOLS)
  if(CFEAR_BUILD_PCL AND CFEAR_BUILD_EXAMPLES)
    set(readme_examples ON)
  else()
    set(readme_examples OFF)
  endif()
  add_test(NAME readme_quick_starts
    COMMAND ${readme_python} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_readme.py quick-starts
      --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR} --data ${CFEAR_SHARED_DATA_DIR}
      "--python-exe=$<$<BOOL:${CFEAR_PYTHON}>:${Python3_EXECUTABLE}>" --examples ${readme_examples})
  set_tests_properties(readme_quick_starts PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The API reference builds, and every public member of the strict headers is documented
# (tools/build_docs.sh, docs/api/strict_headers.txt); without doxygen there is no such test.
find_program(CFEAR_DOXYGEN doxygen)
if(CFEAR_DOXYGEN)
  add_test(NAME api_docs
    COMMAND ${PROJECT_SOURCE_DIR}/tools/build_docs.sh ${CMAKE_CURRENT_BINARY_DIR}/api_docs)
  set_tests_properties(api_docs PROPERTIES TIMEOUT 300)
else()
  message(STATUS "cfear: doxygen not found, so no api_docs test (apt-get install doxygen)")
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

# The layers: no file includes a header of a layer its library does not link, the method
# includes only the standard library and Eigen, and every folder belongs to a layer
# (cmake/check_layers.cmake over the layers this build's targets define). The second test is the
# check on a fixture whose feature header includes the evaluation: it must be named.
add_test(NAME layer_includes
  COMMAND ${CMAKE_COMMAND} -DLAYERS=${PROJECT_BINARY_DIR}/layers.cmake
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME layer_includes_refuses_an_upward_include
  COMMAND ${CMAKE_COMMAND} -DLAYERS=${CMAKE_CURRENT_SOURCE_DIR}/layers/upward/layers.cmake
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layers/upward
    -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layer_includes_refuses_an_upward_include PROPERTIES PASS_REGULAR_EXPRESSION
  "include/cfear/features/upward.h: includes \"cfear/eval/drift_metric.h\" \\(layer folder 'eval'\\), which cfear_method does not link")
# docs/layers.dot (the drawing of docs/design.md) is what the targets give now.
find_program(CFEAR_DOT dot)
if(CFEAR_DOT)
  add_test(NAME layers_drawing_current COMMAND ${PROJECT_SOURCE_DIR}/tools/draw_layers.sh --check)
  set_tests_properties(layers_drawing_current PROPERTIES TIMEOUT 120)
else()
  message(STATUS "cfear: Graphviz's dot not found, so no layers_drawing_current test (apt-get install graphviz)")
endif()
