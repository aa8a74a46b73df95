# A downstream project: only find_package(cfear) and the exported target.
cmake_minimum_required(VERSION 3.16)
project(cfear_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cfear REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cfear::cfear)
