# libFuzzer harnesses over the parsers of cfear::core (CFEAR_BUILD_FUZZERS=ON, clang only).
# The whole core is compiled with coverage instrumentation (fuzzer-no-link) under ASan + UBSan,
# each harness links libFuzzer's main with the same sanitizers. tools/fuzz.sh configures,
# builds, makes the seed corpora at run time from ../shared/data and runs every target.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CFEAR_BUILD_FUZZERS needs clang's libFuzzer: configure with "
                      "CC=clang CXX=clang++ (found ${CMAKE_CXX_COMPILER_ID})")
endif()

# The harnesses encode PNGs themselves (fuzz_navtech_pixels, the seed generator) and repair
# chunk CRCs (fuzz_navtech_png); the core links OpenCV and zlib privately, so find them here.
find_package(ZLIB REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)

# UBSan must abort (not print and go on) for libFuzzer to keep the input as a crash.
set(CFEAR_FUZZ_SANITIZERS address,undefined)
set(CFEAR_FUZZ_COMPILE_FLAGS -fno-omit-frame-pointer -fno-sanitize-recover=undefined)

# Instrument the library under test from here, so the core's CMakeLists stays as it is. The link
# options are PUBLIC: anything else linking the instrumented core gets the sanitizer runtimes.
foreach(layer cfear_method cfear_data cfear_sim cfear_evaluation cfear_run)
  target_compile_options(${layer} PRIVATE -fsanitize=fuzzer-no-link,${CFEAR_FUZZ_SANITIZERS}
                                          ${CFEAR_FUZZ_COMPILE_FLAGS})
  target_link_options(${layer} PUBLIC -fsanitize=${CFEAR_FUZZ_SANITIZERS})
endforeach()
target_compile_options(cfear_studies PRIVATE -fsanitize=fuzzer-no-link,${CFEAR_FUZZ_SANITIZERS}
                                             ${CFEAR_FUZZ_COMPILE_FLAGS})

# cfear_fuzzer(name LIBRARY...): fuzz/<name>.cpp, a libFuzzer executable over cfear::core.
set(CFEAR_FUZZERS "")
function(cfear_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE cfear_core ${ARGN})
  target_compile_options(${name} PRIVATE ${CFEAR_WARNINGS}
                         -fsanitize=fuzzer,${CFEAR_FUZZ_SANITIZERS} ${CFEAR_FUZZ_COMPILE_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${CFEAR_FUZZ_SANITIZERS})
  set(CFEAR_FUZZERS ${CFEAR_FUZZERS} ${name} PARENT_SCOPE)
endfunction()

cfear_fuzzer(fuzz_navtech_png ZLIB::ZLIB)
cfear_fuzzer(fuzz_navtech_pixels opencv_core opencv_imgcodecs)
cfear_fuzzer(fuzz_ground_truth_csv)
cfear_fuzzer(fuzz_mulran_ray_csv)
cfear_fuzzer(fuzz_scan_report_csv)
cfear_fuzzer(fuzz_trajectory_io)
cfear_fuzzer(fuzz_config_text)
cfear_fuzzer(fuzz_pcd_file)
cfear_fuzzer(fuzz_study_file cfear_studies)
cfear_fuzzer(fuzz_polar_scan)
# The ROS message decoders are private to the core (src/datasets/cdr.h).
cfear_fuzzer(fuzz_cdr)
target_include_directories(fuzz_cdr PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The synthetic seeds and dictionaries, written by the library's own writers (no libFuzzer main).
add_executable(cfear_fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(cfear_fuzz_seeds PRIVATE cfear_core opencv_core opencv_imgcodecs)
target_include_directories(cfear_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/src)  # cdr.h
target_compile_options(cfear_fuzz_seeds PRIVATE ${CFEAR_WARNINGS}
                       -fsanitize=fuzzer-no-link,${CFEAR_FUZZ_SANITIZERS} ${CFEAR_FUZZ_COMPILE_FLAGS})

# `cmake --build <dir> --target cfear_fuzzers` builds exactly what tools/fuzz.sh runs.
add_custom_target(cfear_fuzzers DEPENDS ${CFEAR_FUZZERS} cfear_fuzz_seeds)
