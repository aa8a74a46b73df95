# Installs the built project into a scratch prefix, moves the prefix elsewhere (an installed
# package must not depend on where it was installed), checks that the exported targets name
# no file of this machine, then configures, builds and runs two consumer projects against
# the moved prefix: one of cfear::core alone (no PCL anywhere), one of cfear::pcl (a C++-only
# project, with an ICP and an NDT user's code ported by the type name); the Python
# package, if built, imports from there. Any failing step fails the test.
file(REMOVE_RECURSE "${WORK_DIR}")
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
step(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/installed")
file(RENAME "${WORK_DIR}/installed" "${WORK_DIR}/moved")
set(prefix "${WORK_DIR}/moved")

file(GLOB exports "${prefix}/lib*/cmake/cfear/cfearTargets*.cmake")
if(NOT exports)
  message(FATAL_ERROR "no exported targets under ${prefix}")
endif()
foreach(file IN LISTS exports)
  file(READ "${file}" text)
  foreach(forbidden "/usr/" "${SOURCE_DIR}" "${BUILD_DIR}" "${WORK_DIR}" "DISABLE_" "BOOST_")
    string(FIND "${text}" "${forbidden}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${file} names '${forbidden}': exported targets must be relocatable "
                          "and carry no definitions of PCL's own build")
    endif()
  endforeach()
endforeach()

# Every installed header's own includes are installed too (cmake/installed_headers.cmake lists
# the API; an internal header included by it would break every user's build).
file(GLOB_RECURSE installed_headers RELATIVE "${prefix}/include" "${prefix}/include/cfear/*")
foreach(header IN LISTS installed_headers)
  file(STRINGS "${prefix}/include/${header}" includes REGEX "^#include \"cfear/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" included "${line}")
    if(NOT EXISTS "${prefix}/include/${included}")
      message(FATAL_ERROR "installed ${header} includes ${included}, which is not installed "
                          "(add it to cmake/installed_headers.cmake)")
    endif()
  endforeach()
endforeach()
list(LENGTH installed_headers installed_count)
message(STATUS "${installed_count} installed headers, each including only installed ones")

# A sanitizer build of the library needs the sanitizer runtime in the consumers too.
set(flags "")
if(SANITIZE)
  set(flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined
            -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
set(consumers odometry core)
if(WITH_PCL)
  list(APPEND consumers pcl)
endif()
foreach(consumer IN LISTS consumers)
  step(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/consumer/${consumer}"
       -B "${WORK_DIR}/${consumer}" -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
       ${flags})
  step(${CMAKE_COMMAND} --build "${WORK_DIR}/${consumer}")
  step("${WORK_DIR}/${consumer}/${consumer}_consumer" "${DATA_DIR}")
endforeach()
# A PCL user's ICP and NDT code, ported by the type name alone, recovers the known motion.
if(WITH_PCL)
  step("${WORK_DIR}/pcl/icp_port_cfear")
  step("${WORK_DIR}/pcl/ndt_port_cfear")
endif()
# The installed tools find their libraries in the moved prefix too.
if(EXISTS "${prefix}/bin/cfear_eval")
  step("${prefix}/bin/cfear_eval" --version)
endif()
# The installed Python package (CFEAR_PYTHON) imports from the moved prefix, its extension
# finding the libcfear_* layers there, and runs the odometry.
if(PYTHON)
  file(GLOB python_dirs "${prefix}/lib*/python3*/*-packages")
  if(NOT python_dirs)
    message(FATAL_ERROR "no Python package installed under ${prefix}")
  endif()
  list(GET python_dirs 0 python_dir)
  # Lines, not ';': a ';' would split the argument as a CMake list.
  string(CONCAT python_check "import cfear\n"
         "assert cfear.__file__.startswith('${python_dir}/'), cfear.__file__\n"
         "odometry = cfear.RadarOdometry()\n"
         "for scan in cfear.simulate(length_m=20.0): odometry.process(scan)\n"
         "print('python: cfear', cfear.__version__, 'from', cfear.__file__, "
         "len(odometry.trajectory()[0]), 'poses')\n")
  step(${CMAKE_COMMAND} -E env PYTHONPATH=${python_dir} ${PYTHON} -c "${python_check}")
endif()
message(STATUS "consumers built and ran against the moved cfear package")
