# cfear_find_ros1(PREFIX SWITCH HEADERS h... LIBS l...): looks for Debian's ROS 1 headers and
# libraries; sets <PREFIX>_INCLUDES (the folders holding the headers, without duplicates) and
# <PREFIX>_MISSING (what was not found, or "<SWITCH>=OFF" when that option is off) in the
# caller's scope. The ROS bags (src/CMakeLists.txt) and the node (tools/CMakeLists.txt) each use
# it with their own lists. A header is also looked for one folder deeper, as Debian installs
# pluginlib (ROS 2 style: pluginlib/pluginlib/class_loader.hpp).
function(cfear_find_ros1 prefix switch)
  cmake_parse_arguments(ROS "" "" "HEADERS;LIBS" ${ARGN})
  set(includes "")
  set(missing "")
  if(NOT ${switch})
    set(missing "${switch}=OFF")
  endif()
  foreach(header IN LISTS ROS_HEADERS)
    string(MAKE_C_IDENTIFIER "${prefix}_${header}" var)
    get_filename_component(suffix ${header} DIRECTORY)
    find_path(${var} ${header} PATH_SUFFIXES ${suffix})
    if(${var})
      list(APPEND includes ${${var}})
    else()
      list(APPEND missing ${header})
    endif()
  endforeach()
  foreach(lib IN LISTS ROS_LIBS)
    find_library(${prefix}_LIB_${lib} ${lib})
    if(NOT ${prefix}_LIB_${lib})
      list(APPEND missing lib${lib})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES includes)
  set(${prefix}_INCLUDES ${includes} PARENT_SCOPE)
  set(${prefix}_MISSING ${missing} PARENT_SCOPE)
endfunction()
