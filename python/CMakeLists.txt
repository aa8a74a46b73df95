# The Python module `cfear`: a package python/cfear (pure Python: the public names, the stubs)
# around the compiled extension cfear._cfear, which binds cfear::core (not the PCL templates).
# The build tree holds the package in <build>/python, so PYTHONPATH=<build>/python finds it;
# `cmake --install` puts it where the interpreter looks (CFEAR_PYTHON_INSTALL_DIR).
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(FATAL_ERROR "CFEAR_PYTHON needs pybind11 (pybind11-dev) and a Python 3 with its "
                      "development files and NumPy (python3-dev, python3-numpy); found "
                      "pybind11: ${pybind11_FOUND}, Python 3: ${Python3_FOUND} "
                      "(${Python3_EXECUTABLE}). Pick one with -DPython3_EXECUTABLE=...")
endif()

set(CFEAR_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/cfear)

pybind11_add_module(cfear_python
  src/module.cpp
  src/arrays.cpp
  src/polar_scan.cpp
  src/sequences.cpp
  src/odometry.cpp
  src/features.cpp
  src/metrics.cpp
  src/registration.cpp
)
target_link_libraries(cfear_python PRIVATE cfear_core)
target_compile_options(cfear_python PRIVATE ${CFEAR_WARNINGS})
set_target_properties(cfear_python PROPERTIES OUTPUT_NAME _cfear
  LIBRARY_OUTPUT_DIRECTORY ${CFEAR_PYTHON_PACKAGE_DIR})

# The pure-Python part, copied beside the extension (configure_file re-copies on change).
foreach(file __init__.py __init__.pyi py.typed)
  configure_file(cfear/${file} ${CFEAR_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# Install into the interpreter's own site folder when it lies under the install prefix (Debian's
# /usr/local/lib/python3.X/dist-packages for the default prefix /usr/local, the interpreter's
# sysconfig platlib; /usr/lib/python3/dist-packages for /usr; a venv's site-packages for the
# venv), else into <prefix>/lib/python3.X/site-packages (then add that to PYTHONPATH).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE interpreter_platlib OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set(CFEAR_PYTHON_DEFAULT_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
foreach(site IN ITEMS "${interpreter_platlib}" "${Python3_SITEARCH}")
  if(site)
    file(RELATIVE_PATH site_relative "${CMAKE_INSTALL_PREFIX}" "${site}")
    if(NOT site_relative MATCHES "^\\.\\.")
      set(CFEAR_PYTHON_DEFAULT_DIR "${site_relative}")
      break()
    endif()
  endif()
endforeach()
set(CFEAR_PYTHON_INSTALL_DIR "" CACHE STRING
    "Where cmake --install puts the Python package cfear, relative to the install prefix (empty: from the interpreter)")
set(python_install_dir "${CFEAR_PYTHON_INSTALL_DIR}")
if(NOT python_install_dir)
  set(python_install_dir "${CFEAR_PYTHON_DEFAULT_DIR}")
endif()
# The extension finds the libcfear_* layers beside the other installed libraries, wherever the prefix
# is copied to.
file(RELATIVE_PATH module_to_lib "/${python_install_dir}/cfear" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(cfear_python PROPERTIES INSTALL_RPATH "$ORIGIN/${module_to_lib}")
install(TARGETS cfear_python LIBRARY DESTINATION ${python_install_dir}/cfear)
install(FILES cfear/__init__.py cfear/__init__.pyi cfear/py.typed
        DESTINATION ${python_install_dir}/cfear)
message(STATUS "cfear: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), installs "
               "into <prefix>/${python_install_dir}")

# pytest, one CTest entry per test file so that ctest -j runs them side by side.
if(CFEAR_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                  RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(STATUS "cfear: no pytest for ${Python3_EXECUTABLE} (python3-pytest): the Python "
                   "tests are not registered")
  else()
    get_filename_component(data_dir "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
    file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
    foreach(test_file ${python_tests})
      get_filename_component(test_name ${test_file} NAME_WE)
      string(REGEX REPLACE "^test_" "" test_name ${test_name})
      add_test(NAME python_${test_name}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${test_file})
      set_tests_properties(python_${test_name} PROPERTIES ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CFEAR_DATA_DIR=${data_dir};CFEAR_TOOLS_DIR=${PROJECT_BINARY_DIR}/tools;CFEAR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    endforeach()
  endif()
endif()
