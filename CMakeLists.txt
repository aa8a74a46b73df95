cmake_minimum_required(VERSION 3.16)
# C is enabled because VTK's (and PCL's) MPI target asks for it.
project(cfear VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CFEAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CFEAR_BUILD_TOOLS "Build the command-line tools" ON)
option(CFEAR_BUILD_EXAMPLES "Build the PCL usage examples" ON)
option(CFEAR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CFEAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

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

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)
# FLANN's headers (compiled into our k-d tree instantiations) call LZ4 directly.
find_library(LZ4_LIBRARY NAMES lz4 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PCL 1.13 REQUIRED COMPONENTS common io filters search kdtree features registration)
# PCL's config adds -march=native style flags and definitions for its own build; take only
# what a consumer needs.
list(REMOVE_ITEM PCL_DEFINITIONS "-march=native")

set(CFEAR_WARNINGS -Wall -Wextra -Wpedantic)
include(GNUInstallDirs)

# One library: the radar core (no PCL templates in its headers) and the PCL extension,
# whose template bodies are instantiated in a few translation units under pcl_ext/src.
add_library(cfear
  src/io/atomic_file.cpp
  src/io/text_fields.cpp
  src/polar_scan.cpp
  src/pose.cpp
  src/io/trajectory_io.cpp
  src/datasets/navtech_png.cpp
  src/datasets/png_file.cpp
  src/datasets/oxford_ground_truth.cpp
  src/datasets/boreas_ground_truth.cpp
  src/datasets/mulran_ground_truth.cpp
  src/datasets/mulran_scan.cpp
  src/datasets/scan_sequence.cpp
  src/datasets/oxford_sequence.cpp
  src/datasets/boreas_sequence.cpp
  src/datasets/mulran_sequence.cpp
  src/features/k_strongest.cpp
  src/features/motion_compensation.cpp
  src/features/hash_grid.cpp
  src/features/grid_features.cpp
  src/io/cartesian_image.cpp
  src/features/surface_feature.cpp
  src/registration/registration_params.cpp
  src/registration/correspondence_weight.cpp
  src/registration/schedule.cpp
  src/registration/keyframe_view.cpp
  src/registration/keyframe.cpp
  src/registration/association.cpp
  src/registration/linear_system.cpp
  src/registration/levenberg_marquardt.cpp
  src/registration/convergence.cpp
  src/registration/covariance.cpp
  src/registration/degeneracy.cpp
  src/registration/scan_to_keyframes.cpp
  src/eval/drift_metric.cpp
  src/odometry/radar_odometry.cpp
  src/odometry/cfear_matcher.cpp
  src/odometry/odometry_config.cpp
  src/sim/motion_profile.cpp
  src/sim/path_index.cpp
  src/sim/world.cpp
  src/sim/world_builder.cpp
  src/sim/sensor_preset.cpp
  src/sim/radar_simulator.cpp
  src/sim/simulated_sequence.cpp
  src/sim/sequence_writer.cpp
  pcl_ext/src/radar_k_strongest.cpp
  pcl_ext/src/polar_cloud.cpp
  pcl_ext/src/pcd_io.cpp
  pcl_ext/src/radar_cloud.cpp
  pcl_ext/src/surface_cloud.cpp
  pcl_ext/src/grid_normal_estimation.cpp
  pcl_ext/src/hash_grid_search.cpp
  pcl_ext/src/point_to_distribution_registration.cpp
)
add_library(cfear::cfear ALIAS cfear)
target_include_directories(cfear PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/pcl_ext/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(cfear PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(cfear SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_compile_definitions(cfear PUBLIC ${PCL_DEFINITIONS})
target_link_libraries(cfear
  PUBLIC Eigen3::Eigen ${PCL_COMMON_LIBRARIES} ${PCL_FILTERS_LIBRARIES} ${PCL_IO_LIBRARIES}
         ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_REGISTRATION_LIBRARIES} ${LZ4_LIBRARY}
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs ZLIB::ZLIB)
target_compile_options(cfear PRIVATE ${CFEAR_WARNINGS})
set_target_properties(cfear PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The PCL registrations a user would try instead (ICP, GICP, NDT, NDT-2D) as matchers for
# the same odometry pipeline; cfear_compare runs them side by side with CFEAR.
add_library(cfear_baselines
  pcl_ext/src/baselines/pcl_submap_matcher.cpp
  pcl_ext/src/baselines/pcl_icp.cpp
  pcl_ext/src/baselines/pcl_ndt.cpp)
add_library(cfear::cfear_baselines ALIAS cfear_baselines)
target_link_libraries(cfear_baselines PUBLIC cfear)
# GCC 12 reports Eigen's aligned loads inside PCL's ICP/NDT templates as out of bounds (a
# known false positive of -Warray-bounds with Eigen); the warning is off for these files only.
target_compile_options(cfear_baselines PRIVATE ${CFEAR_WARNINGS} -Wno-array-bounds)
set_target_properties(cfear_baselines PROPERTIES POSITION_INDEPENDENT_CODE ON)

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

# Install and export as a CMake package: find_package(cfear) -> cfear::cfear.

include(CMakePackageConfigHelpers)
install(TARGETS cfear cfear_baselines EXPORT cfearTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/cfear pcl_ext/include/cfear DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT cfearTargets NAMESPACE cfear:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cfear)
configure_package_config_file(cmake/cfearConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/cfearConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cfear)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cfearConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cfearConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/cfearConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cfear)

# Offscreen rendering of result figures with VTK (a separate library: the core does not need
# VTK). Debian's VTK 9.1 renders through X only; cfear::render::EnsureXDisplay provides one.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel ChartsCore ViewsContext2D RenderingCore
  RenderingOpenGL2 RenderingContextOpenGL2 RenderingFreeType RenderingAnnotation IOImage InteractionStyle)
find_package(X11 REQUIRED)
add_library(cfear_vtk src/render/x_display.cpp src/render/plots.cpp)
target_link_libraries(cfear_vtk PUBLIC cfear PRIVATE ${VTK_LIBRARIES} X11::X11)
target_compile_options(cfear_vtk PRIVATE ${CFEAR_WARNINGS})
vtk_module_autoinit(TARGETS cfear_vtk MODULES ${VTK_LIBRARIES})
