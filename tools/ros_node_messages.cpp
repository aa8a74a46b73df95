#include "ros_node_messages.h"

#include <cstring>

namespace cfear::ros_node {

ImageMessage imageOf(const sensor_msgs::Image& msg) {
  ImageMessage image;
  image.stamp_ns = static_cast<std::int64_t>(msg.header.stamp.toNSec());
  image.frame_id = msg.header.frame_id;
  image.height = msg.height;
  image.width = msg.width;
  image.encoding = msg.encoding;
  image.is_bigendian = msg.is_bigendian;
  image.step = msg.step;
  image.data = msg.data;
  return image;
}

std_msgs::Header headerOf(std::int64_t stamp_ns, const std::string& frame_id) {
  std_msgs::Header header;
  header.stamp.fromNSec(static_cast<std::uint64_t>(stamp_ns));  // a live scan's stamp is >= 0
  header.frame_id = frame_id;
  return header;
}

nav_msgs::Odometry odometryOf(const OdometryMessage& pose,
                              const Eigen::Matrix3d& covariance_xy_yaw) {
  nav_msgs::Odometry msg;
  msg.header = headerOf(pose.stamp_ns, pose.frame_id);
  msg.child_frame_id = pose.child_frame_id;
  msg.pose.pose.position.x = pose.position[0];
  msg.pose.pose.position.y = pose.position[1];
  msg.pose.pose.position.z = pose.position[2];
  msg.pose.pose.orientation.x = pose.orientation[0];
  msg.pose.pose.orientation.y = pose.orientation[1];
  msg.pose.pose.orientation.z = pose.orientation[2];
  msg.pose.pose.orientation.w = pose.orientation[3];
  // The 6x6 covariance is row-major over (x, y, z, roll, pitch, yaw); the registration
  // constrains x, y and yaw only, the rest stays zero.
  const int index[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      msg.pose.covariance[6 * index[r] + index[c]] = covariance_xy_yaw(r, c);
  return msg;
}

tf2_msgs::TFMessage transformOf(const nav_msgs::Odometry& odometry) {
  geometry_msgs::TransformStamped transform;
  transform.header = odometry.header;
  transform.child_frame_id = odometry.child_frame_id;
  transform.transform.translation.x = odometry.pose.pose.position.x;
  transform.transform.translation.y = odometry.pose.pose.position.y;
  transform.transform.translation.z = odometry.pose.pose.position.z;
  transform.transform.rotation = odometry.pose.pose.orientation;
  tf2_msgs::TFMessage msg;
  msg.transforms.push_back(transform);
  return msg;
}

sensor_msgs::PointCloud2 cloudOf(const std::vector<SurfaceFeature>& world_features,
                                 const std_msgs::Header& header) {
  sensor_msgs::PointCloud2 msg;
  msg.header = header;
  for (const char* name : {"x", "y", "z"}) {
    sensor_msgs::PointField field;
    field.name = name;
    field.offset = static_cast<std::uint32_t>(4 * msg.fields.size());
    field.datatype = sensor_msgs::PointField::FLOAT32;
    field.count = 1;
    msg.fields.push_back(field);
  }
  msg.height = 1;
  msg.width = static_cast<std::uint32_t>(world_features.size());
  msg.is_bigendian = false;  // the host's order: x86 and ARM Linux are little-endian
  msg.point_step = 12;
  msg.row_step = msg.point_step * msg.width;
  msg.is_dense = true;
  msg.data.resize(msg.row_step);
  std::uint8_t* out = msg.data.data();
  for (const SurfaceFeature& f : world_features) {
    const float xyz[3] = {static_cast<float>(f.mean.x()), static_cast<float>(f.mean.y()), 0.0f};
    std::memcpy(out, xyz, sizeof xyz);
    out += sizeof xyz;
  }
  return msg;
}

}  // namespace cfear::ros_node
