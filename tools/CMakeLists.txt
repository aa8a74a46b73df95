# The command-line tools: each parses its arguments, calls the libraries and reports.
add_library(cfear_cli STATIC cli_args.cpp progress.cpp bag_flags.cpp)
target_link_libraries(cfear_cli PUBLIC cfear_core)
target_include_directories(cfear_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(cfear_cli PRIVATE ${CFEAR_WARNINGS})

function(cfear_tool name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE cfear_cli ${ARGN})
  target_compile_options(${name} PRIVATE ${CFEAR_WARNINGS})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

cfear_tool(cfear_convert cfear_pcl)
target_sources(cfear_convert PRIVATE scans_to_pcd.cpp)
cfear_tool(cfear_simulate)
cfear_tool(cfear_realism)
cfear_tool(cfear_eval)
cfear_tool(cfear_odometry)
target_sources(cfear_odometry PRIVATE run_summary.cpp)
cfear_tool(cfear_compare cfear_baselines)
# cfear_compare's engine: CFEAR's presets against the PCL baselines, in lockstep.
target_sources(cfear_compare PRIVATE comparison.cpp)
target_compile_options(cfear_compare PRIVATE -Wno-array-bounds)  # as cfear_baselines: Eigen in PCL's templates
cfear_tool(cfear_study cfear_studies)
target_sources(cfear_study PRIVATE study_figures.cpp)
cfear_tool(cfear_diagnose)
target_sources(cfear_diagnose PRIVATE drive_diagnosis.cpp)
if(CFEAR_BUILD_RENDER)
  cfear_tool(cfear_render cfear_vtk cfear_pcl)
  # Rendering is optional in these.
  foreach(tool cfear_odometry cfear_compare cfear_study cfear_diagnose)
    target_link_libraries(${tool} PRIVATE cfear_vtk)
    target_compile_definitions(${tool} PRIVATE CFEAR_WITH_RENDER)
  endforeach()
endif()

# ---- The ROS 1 node (cfear_ros_node.cpp): built when Debian's roscpp and the message headers
# are found, else one STATUS line says why. Its own block, as the ROS bags block of
# src/CMakeLists.txt. ----
option(CFEAR_ROS_NODE "Build cfear_ros_node when Debian's roscpp is found" ON)
set(CFEAR_ROS_NODE_HEADERS ros/ros.h sensor_msgs/Image.h sensor_msgs/PointCloud2.h
    nav_msgs/Odometry.h tf2_msgs/TFMessage.h std_msgs/Float64.h)
set(CFEAR_ROS_NODE_LIBS roscpp rosconsole roscpp_serialization rostime cpp_common)
cfear_find_ros1(CFEAR_ROS_NODE CFEAR_ROS_NODE HEADERS ${CFEAR_ROS_NODE_HEADERS}
                LIBS ${CFEAR_ROS_NODE_LIBS})
if(CFEAR_ROS_NODE_MISSING)
  message(STATUS "cfear: no cfear_ros_node (not found or off: ${CFEAR_ROS_NODE_MISSING}; "
                 "Debian's libroscpp-dev and the message packages provide them)")
else()
  # roscpp for the node and its test (tests/tools/test_ros_node.cpp); not installed. Target
  # include folders are filtered of the compiler's own, so /usr/include stays implicit.
  add_library(cfear_roscpp INTERFACE)
  target_include_directories(cfear_roscpp SYSTEM INTERFACE ${CFEAR_ROS_NODE_INCLUDES})
  target_link_libraries(cfear_roscpp INTERFACE ${CFEAR_ROS_NODE_LIBS})
  cfear_tool(cfear_ros_node cfear_roscpp)
  target_sources(cfear_ros_node PRIVATE ros_node_messages.cpp)
endif()
# ---- end of the ROS 1 node block ----
