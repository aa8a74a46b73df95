# Installs the built project into a scratch prefix, moves the prefix elsewhere (an installed
# package must not depend on where it was installed), checks that the exported targets name
# no file of this machine, then configures, builds and runs two consumer projects against
# the moved prefix: one of cfear::core alone (no PCL anywhere), one of cfear::pcl; the Python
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

# A sanitizer build of the library needs the sanitizer runtime in the consumers too.
set(flags "")
if(SANITIZE)
  set(flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined
            -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
set(consumers core)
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
# The installed tools find their libraries in the moved prefix too.
if(EXISTS "${prefix}/bin/cfear_eval")
  step("${prefix}/bin/cfear_eval" --version)
endif()
# The installed Python package (CFEAR_PYTHON) imports from the moved prefix, its extension
# finding libcfear_core there, and runs the odometry.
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
