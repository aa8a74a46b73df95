# The pipeline: cfear::core only.
foreach(test test_odometry test_pipeline test_config test_boreas_prediction_file
        test_scan_prefetcher test_no_allocation)
  cfear_test(${test} cfear_core)
endforeach()
