# cfear::study: evaluation studies over many sequences and settings (study files, job
# folders, lockstep tasks, Slurm and GNU parallel submission, reports). yaml-cpp is private.
find_package(yaml-cpp REQUIRED)
add_library(cfear_studies
  study_file.cpp
  setting.cpp
  study_sequences.cpp
  study_plan.cpp
  study_cost.cpp
  study_runner.cpp
  cluster_submit.cpp
  study_results.cpp
  study_report.cpp
)
add_library(cfear::study ALIAS cfear_studies)
set_target_properties(cfear_studies PROPERTIES EXPORT_NAME study POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(cfear_studies PUBLIC cfear_core PRIVATE yaml-cpp)
target_compile_options(cfear_studies PRIVATE ${CFEAR_WARNINGS})
# The core's private headers (text_fields.h: the strict number parsing every reader shares).
target_include_directories(cfear_studies PRIVATE ${PROJECT_SOURCE_DIR}/src)
cfear_no_undefined(cfear_studies)
cfear_layer(cfear_studies study)
install(TARGETS cfear_studies EXPORT cfearTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
