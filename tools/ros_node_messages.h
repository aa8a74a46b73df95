#pragma once
// cfear_ros_node's conversions between roscpp's message types and the plain structs of
// cfear/datasets/ros_messages.h (which the bag readers share), kept apart from the node.
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <Eigen/Core>
#include <vector>

#include "cfear/datasets/ros_messages.h"
#include "cfear/features/surface_feature.h"

namespace cfear::ros_node {

ImageMessage imageOf(const sensor_msgs::Image& msg);
std_msgs::Header headerOf(std::int64_t stamp_ns, const std::string& frame_id);
// The registration's covariance of (x, y, yaw) in the 6x6 one of (x, y, z, roll, pitch, yaw).
nav_msgs::Odometry odometryOf(const OdometryMessage& pose,
                              const Eigen::Matrix3d& covariance_xy_yaw);
// The same transform as a /tf message.
tf2_msgs::TFMessage transformOf(const nav_msgs::Odometry& odometry);
// Surface points in the world frame as x, y, z float32 points (z = 0).
sensor_msgs::PointCloud2 cloudOf(const std::vector<SurfaceFeature>& world_features,
                                 const std_msgs::Header& header);

}  // namespace cfear::ros_node
