# cmake -DLAYERS=<build>/layers.cmake -DSOURCE_DIR=<source> -P cmake/check_layers.cmake
# Fails, naming the file and the line, when a header or source of one layer includes a header
# of a layer its library does not link (up or across), when the method (cfear::odometry)
# includes anything but the standard library and Eigen, or when a folder of include/cfear, src
# or pcl_ext belongs to no layer. The layers and what each may include come from the build's
# own targets (cmake/layers.cmake).
cmake_minimum_required(VERSION 3.16)
include(${LAYERS})

set(known "")
foreach(target IN LISTS CFEAR_LAYERS)
  list(APPEND known ${CFEAR_LAYER_${target}_FOLDERS})
endforeach()

function(folder_files folder out)
  if(folder STREQUAL ".")
    file(GLOB files ${SOURCE_DIR}/include/cfear/*.h ${SOURCE_DIR}/src/*.cpp ${SOURCE_DIR}/src/*.h)
  elseif(folder STREQUAL "pcl")
    file(GLOB files ${SOURCE_DIR}/pcl_ext/include/cfear/pcl/*.h
         ${SOURCE_DIR}/pcl_ext/include/cfear/pcl/impl/*.hpp ${SOURCE_DIR}/pcl_ext/src/*.cpp)
  elseif(folder STREQUAL "baselines")
    file(GLOB files ${SOURCE_DIR}/pcl_ext/include/cfear/baselines/*.h
         ${SOURCE_DIR}/pcl_ext/src/baselines/*.cpp ${SOURCE_DIR}/pcl_ext/src/baselines/*.h)
  else()
    file(GLOB files ${SOURCE_DIR}/include/cfear/${folder}/*.h ${SOURCE_DIR}/src/${folder}/*.cpp
         ${SOURCE_DIR}/src/${folder}/*.h)
  endif()
  set(${out} ${files} PARENT_SCOPE)
endfunction()

set(failures 0)
set(checked 0)
foreach(target IN LISTS CFEAR_LAYERS)
  set(may ${CFEAR_LAYER_${target}_FOLDERS} ${CFEAR_LAYER_${target}_MAY_INCLUDE})
  foreach(folder IN LISTS CFEAR_LAYER_${target}_FOLDERS)
    folder_files(${folder} files)
    foreach(file IN LISTS files)
      math(EXPR checked "${checked} + 1")
      file(RELATIVE_PATH shown ${SOURCE_DIR} ${file})
      file(STRINGS ${file} lines REGEX "^#include")
      foreach(line IN LISTS lines)
        if(line MATCHES "^#include \"([^\"]+)\"")
          set(header ${CMAKE_MATCH_1})
          if(header MATCHES "^cfear/([^/]+)/")
            set(included ${CMAKE_MATCH_1})
          elseif(header MATCHES "^cfear/[^/]+$")
            set(included ".")
          elseif(header MATCHES "^([^/]+)/" AND CMAKE_MATCH_1 IN_LIST known)
            set(included ${CMAKE_MATCH_1})  # a private header of another folder of src/
          else()
            get_filename_component(beside ${file} DIRECTORY)
            if(NOT EXISTS ${beside}/${header} AND EXISTS ${SOURCE_DIR}/src/${header})
              set(included ".")  # a private header of the method's own files (src/*.h)
            else()
              set(included ${folder})  # beside the file
            endif()
          endif()
          if(NOT included IN_LIST may)
            message(NOTICE "${shown}: includes \"${header}\" (layer folder '${included}'), "
                                   "which ${target} does not link")
            math(EXPR failures "${failures} + 1")
          endif()
        elseif(target STREQUAL "cfear_method" AND line MATCHES "^#include <([^>]+/[^>]+)>"
               AND NOT CMAKE_MATCH_1 MATCHES "^Eigen/")
          message(NOTICE "${shown}: includes <${CMAKE_MATCH_1}>: the method (cfear::odometry) "
                                 "depends on the standard library and Eigen alone")
          math(EXPR failures "${failures} + 1")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()

# Every folder holding the libraries' code belongs to a layer.
file(GLOB folders LIST_DIRECTORIES true ${SOURCE_DIR}/include/cfear/* ${SOURCE_DIR}/src/*)
foreach(path IN LISTS folders)
  if(IS_DIRECTORY ${path})
    get_filename_component(name ${path} NAME)
    if(NOT name IN_LIST known)
      file(RELATIVE_PATH shown ${SOURCE_DIR} ${path})
      message(NOTICE "${shown}/: belongs to no layer (cfear_layer in its CMakeLists.txt)")
      math(EXPR failures "${failures} + 1")
    endif()
  endif()
endforeach()

if(failures GREATER 0)
  message(FATAL_ERROR "check_layers: ${failures} include(s) against the layers")
endif()
message(STATUS "check_layers: ${checked} files, every include within its layer or below")
