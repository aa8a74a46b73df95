# The PCL adapters and the PCL baselines.
foreach(test test_radar_k_strongest_filter test_grid_normal_estimation test_hash_grid_search
        test_point_to_distribution_registration test_pcd_files test_registration_pcl_settings
        test_registration_custom_point)
  cfear_test(${test} cfear_pcl cfear_core)
endforeach()
cfear_test(test_pcl_baselines cfear_baselines cfear_core)
