# A downstream user of the method alone: find_package(cfear COMPONENTS odometry) needs Eigen and
# nothing else (no OpenCV, PCL or VTK), and runs the odometry on scans it makes itself.
cmake_minimum_required(VERSION 3.16)
project(cfear_odometry_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cfear REQUIRED COMPONENTS odometry)
foreach(other opencv_core pcl_common)
  if(TARGET ${other})
    message(FATAL_ERROR "finding cfear::odometry alone brought in ${other}")
  endif()
endforeach()
add_executable(odometry_consumer main.cpp)
target_link_libraries(odometry_consumer PRIVATE cfear::odometry)
