# cfear::pcl: point types and thin PCL-style adapters over the core, laid out the PCL way
# (include/cfear/pcl/, impl/*.hpp, explicit instantiations in src/). PCL's targets are the
# public dependency: their include folders and definitions reach users through them.
find_package(PCL 1.13 REQUIRED COMPONENTS common io filters search kdtree registration)
# FLANN's headers, compiled into every k-d tree instantiation (ours and our users'), call LZ4;
# FLANN's own CMake package carries that dependency, PCL's kdtree target does not.
find_package(flann REQUIRED NO_MODULE)

add_library(cfear_pcl
  src/radar_k_strongest.cpp
  src/polar_cloud.cpp
  src/radar_cloud.cpp
  src/surface_cloud.cpp
  src/pcd_io.cpp
  src/grid_normal_estimation.cpp
  src/hash_grid_search.cpp
  src/point_to_distribution_registration.cpp
)
add_library(cfear::pcl ALIAS cfear_pcl)
set_target_properties(cfear_pcl PROPERTIES EXPORT_NAME pcl POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(cfear_pcl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cfear_pcl
  PUBLIC cfear_data pcl_common pcl_io pcl_filters pcl_search pcl_kdtree pcl_registration
         flann::flann_cpp)
target_compile_options(cfear_pcl PRIVATE ${CFEAR_WARNINGS})
cfear_no_undefined(cfear_pcl)
cfear_layer(cfear_pcl pcl)
install(TARGETS cfear_pcl EXPORT cfearTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
cfear_install_headers(${CMAKE_CURRENT_SOURCE_DIR}/include ${CFEAR_PCL_HEADERS})

add_subdirectory(src/baselines)
