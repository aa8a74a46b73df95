# A downstream PCL user: only find_package(cfear COMPONENTS pcl) and the exported target.
cmake_minimum_required(VERSION 3.16)
project(cfear_pcl_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cfear REQUIRED COMPONENTS pcl)
add_executable(pcl_consumer main.cpp)
target_link_libraries(pcl_consumer PRIVATE cfear::pcl)
