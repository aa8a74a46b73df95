# A downstream PCL user: only find_package(cfear COMPONENTS pcl) and the exported targets, in
# a C++-only project (PCL's config pulls in VTK, whose MPI target needs C: cfear's config
# enables it). The ICP and NDT ports are built twice, with PCL's type and with cfear's.
cmake_minimum_required(VERSION 3.16)
project(cfear_pcl_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cfear REQUIRED COMPONENTS pcl)
add_executable(pcl_consumer main.cpp)
target_link_libraries(pcl_consumer PRIVATE cfear::pcl)
foreach(port icp ndt)
  if(port STREQUAL icp)
    set(pcl_type pcl::IterativeClosestPoint)
  else()
    set(pcl_type pcl::NormalDistributionsTransform)
  endif()
  add_executable(${port}_port_pcl ${port}_port.cpp)
  target_compile_definitions(${port}_port_pcl PRIVATE REGISTRATION=${pcl_type})
  add_executable(${port}_port_cfear ${port}_port.cpp)
  target_compile_definitions(${port}_port_cfear
    PRIVATE REGISTRATION=cfear::PointToDistributionRegistration)
  foreach(variant pcl cfear)  # the umbrella target serves as well as the component
    target_link_libraries(${port}_port_${variant} PRIVATE cfear::cfear)
  endforeach()
endforeach()
