# cfear::baselines: the PCL registrations a user would try instead of CFEAR (ICP, GICP, NDT,
# NDT-2D) as ScanMatchers of the same odometry pipeline (cfear_compare's engine is the tool's: tools/comparison.cpp).
add_library(cfear_baselines pcl_submap_matcher.cpp pcl_icp.cpp pcl_ndt.cpp)
add_library(cfear::baselines ALIAS cfear_baselines)
set_target_properties(cfear_baselines PROPERTIES EXPORT_NAME baselines POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(cfear_baselines PUBLIC cfear_pcl)
cfear_no_undefined(cfear_baselines)
cfear_layer(cfear_baselines baselines)
# GCC 12 reports Eigen's aligned loads inside PCL's ICP/NDT templates as out of bounds (a
# known false positive of -Warray-bounds with Eigen); the warning is off for these files only.
target_compile_options(cfear_baselines PRIVATE ${CFEAR_WARNINGS} -Wno-array-bounds)
install(TARGETS cfear_baselines EXPORT cfearTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
cfear_install_headers(${CMAKE_CURRENT_SOURCE_DIR}/../../include ${CFEAR_BASELINES_HEADERS})
