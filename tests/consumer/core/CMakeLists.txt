# A downstream user of the radar core alone: find_package(cfear COMPONENTS core) must not need
# PCL (nor VTK), and PCL's headers must not be on the include path.
cmake_minimum_required(VERSION 3.16)
project(cfear_core_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cfear REQUIRED COMPONENTS core)
if(TARGET pcl_common)
  message(FATAL_ERROR "finding cfear::core alone brought in PCL")
endif()
add_executable(core_consumer main.cpp)
target_link_libraries(core_consumer PRIVATE cfear::core)
