# The pipeline: cfear::core only.
foreach(test test_odometry)
  cfear_test(${test} cfear_core)
endforeach()
