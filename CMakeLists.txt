cmake_minimum_required(VERSION 3.16)
# C is enabled because VTK's (and PCL's) MPI target asks for it.
project(cfear VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build shared libraries (OFF: static)" ON)
option(CFEAR_BUILD_PCL "Build the PCL extension (cfear::pcl) and the PCL baselines (cfear::baselines)" ON)
option(CFEAR_BUILD_RENDER "Build the offscreen VTK figures (cfear::vtk)" ON)
option(CFEAR_BUILD_TOOLS "Build the command-line tools (needs CFEAR_BUILD_PCL)" ON)
option(CFEAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CFEAR_BUILD_EXAMPLES "Build the PCL usage examples" ON)
option(CFEAR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CFEAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CFEAR_BUILD_FUZZERS "Build the libFuzzer harnesses of the core's parsers (clang only)" OFF)
# The Python module `cfear` over cfear::core (python/): on by default when pybind11 and a
# Python 3 with its development files and NumPy are found. Debian's /usr/bin/python3 has
# NumPy (python3-numpy); another interpreter first on PATH may not: pick one with
# -DPython3_EXECUTABLE=/usr/bin/python3 (tools/build.sh does when it finds it).
find_package(Python3 3.8 QUIET COMPONENTS Interpreter Development.Module NumPy)
set(PYBIND11_FINDPYTHON ON)  # pybind11 takes the interpreter found above
find_package(pybind11 2.6 CONFIG QUIET)
set(CFEAR_PYTHON_DEFAULT OFF)
# Not under the sanitizers: an ASan-instrumented extension does not load into an interpreter
# built without ASan ("ASan runtime does not come first").
if(pybind11_FOUND AND Python3_FOUND AND NOT CFEAR_SANITIZE)
  set(CFEAR_PYTHON_DEFAULT ON)
endif()
option(CFEAR_PYTHON "Build the Python module cfear (needs pybind11, Python 3 development files, NumPy)"
       ${CFEAR_PYTHON_DEFAULT})
if(CFEAR_BUILD_TOOLS AND NOT CFEAR_BUILD_PCL)
  message(FATAL_ERROR "CFEAR_BUILD_TOOLS needs CFEAR_BUILD_PCL (the tools read and write PCD files)")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(CFEAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Under AddressSanitizer Eigen switches to its own aligned allocator (Memory.h checks
  # __SANITIZE_ADDRESS__), while Debian's PCL libraries, built without it, use malloc: an
  # Eigen vector allocated in libpcl_filters and freed in our code (NDT's voxel leaves) is
  # then freed the wrong way. glibc's and ASan's malloc both align to 16 bytes, which is all
  # Eigen needs without AVX, so keep malloc on both sides.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

include(GNUInstallDirs)
# Which headers are installed (the API the docs describe), and a function that installs a list.
include(cmake/installed_headers.cmake)
# The layers as data (cfear_layer), for the include check of tests/layers.
include(cmake/layers.cmake)
# Debian's ROS 1, optional (the bags of cfear::data, cfear_ros_node).
include(cmake/find_ros1.cmake)
function(cfear_install_headers root)
  foreach(header IN LISTS ARGN)
    get_filename_component(folder ${header} DIRECTORY)
    install(FILES ${root}/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${folder})
  endforeach()
endfunction()
set(CFEAR_WARNINGS -Wall -Wextra -Wpedantic)
# Installed programs find the libraries beside them, wherever the prefix is copied to.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# The generated version header (the project version and the commit it was configured at).
find_package(Git QUIET)
set(CFEAR_GIT_REVISION "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --exclude=*
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE CFEAR_GIT_REVISION
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/include/cfear/version.h @ONLY)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The layers, each a library of its own: the core's (cfear::odometry, data, sim, eval, run; no
# PCL), cfear::study, cfear::vtk, cfear::pcl and cfear::baselines.
add_subdirectory(src)
if(CFEAR_BUILD_PCL)
  add_subdirectory(pcl_ext)
endif()
if(CFEAR_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(CFEAR_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(CFEAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CFEAR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/benchmarks)
endif()
if(CFEAR_PYTHON)
  add_subdirectory(python)
else()
  message(STATUS "cfear: no Python module (pybind11 found: ${pybind11_FOUND}; Python 3 with "
                 "Development.Module and NumPy found: ${Python3_FOUND}, ${Python3_EXECUTABLE}; "
                 "CFEAR_SANITIZE ${CFEAR_SANITIZE})")
endif()
if(CFEAR_BUILD_FUZZERS)  # tools/fuzz.sh configures this build
  add_subdirectory(fuzz)
endif()
# What each layer may include, from the targets just defined (tests/layers checks it).
cfear_write_layers(${PROJECT_BINARY_DIR}/layers.cmake)

# Install and export as a CMake package: find_package(cfear [COMPONENTS core pcl baselines vtk])
# -> cfear::core, cfear::pcl, cfear::baselines, cfear::vtk. Only names travel in the exported
# targets (Eigen3::Eigen, PCL's pcl_* targets), which the package's config file finds again on
# the consumer's machine, so the installed prefix can be copied elsewhere.
include(CMakePackageConfigHelpers)
cfear_install_headers(${PROJECT_SOURCE_DIR}/include ${CFEAR_CORE_HEADERS})
install(FILES ${PROJECT_BINARY_DIR}/generated/include/cfear/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cfear)
install(EXPORT cfearTargets NAMESPACE cfear:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cfear)
set(CFEAR_COMPONENTS odometry data sim eval run core study)
if(CFEAR_BUILD_RENDER)
  list(APPEND CFEAR_COMPONENTS vtk)
endif()
if(CFEAR_BUILD_PCL)
  list(APPEND CFEAR_COMPONENTS pcl baselines)
endif()
# cfear::cfear in this build too (add_subdirectory users), as the installed config makes it.
add_library(cfear_all INTERFACE)
foreach(component IN LISTS CFEAR_COMPONENTS)
  target_link_libraries(cfear_all INTERFACE cfear::${component})
endforeach()
add_library(cfear::cfear ALIAS cfear_all)
configure_package_config_file(cmake/cfearConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/cfearConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cfear)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cfearConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cfearConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/cfearConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cfear)
