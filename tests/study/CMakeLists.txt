# Studies: study files and plans (unit tests), the report on the authors' published runs, and
# whole studies end to end: killed and resumed, on a private Slurm, through GNU parallel.
cfear_test(test_study_file cfear_studies)
cfear_test(test_published_results cfear_studies)
cfear_test(test_study_report cfear_studies)
if(CFEAR_BUILD_TOOLS)
  foreach(script study_resume study_slurm study_parallel)
    add_test(NAME ${script}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_${script}.sh $<TARGET_FILE:cfear_study>)
    # 77: what cannot run here (no Slurm, no GNU parallel) says so and is reported as skipped
    set_tests_properties(${script} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  endforeach()
endif()
