// cfear_ros_node: CFEAR radar odometry live, as a ROS 1 node. Subscribes to the polar scans
// (sensor_msgs/Image, the layouts of cfear/datasets/ros_messages.h) and publishes, for every
// scan it processes:
//   /cfear/odometry      nav_msgs/Odometry, kWorldFrameId -> kRadarFrameId, at the scan's
//                        timestamp (mid-sweep), the registration's covariance in x, y, yaw
//   /tf                  tf2_msgs/TFMessage holding the same transform
//   /cfear/confidence    std_msgs/Float64, ScanReport::confidence (0..1)
// and, for every scan that becomes a keyframe, /cfear/keyframe_map: sensor_msgs/PointCloud2
// of that keyframe's surface points in the world frame (x, y, z float32; z = 0). A keyframe
// is made at most every keyframe_distance_m or keyframe_angle_deg, so that topic runs at a
// fraction of the scan rate; the node keeps no map (rviz's Decay Time accumulates one).
//
// Private parameters (the names of cfear_odometry's flags): ~preset, ~config, ~set, and what
// the image does not say: ~scan_topic, ~range_resolution, ~layout. A bad parameter ends the
// node with one line and exit code 1; a scan that does not decode or whose stamp does not
// increase is skipped with one ROS_ERROR line naming the topic and the message.
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Float64.h>
#include <tf2_msgs/TFMessage.h>

#include <cstring>
#include <set>

#include "cfear/datasets/ros_messages.h"
#include "cfear/enum_names.h"
#include "cfear/error.h"
#include "cfear/io/config_file.h"
#include "cfear/odometry/radar_odometry.h"
#include "cli_args.h"

namespace {

const char* kUsage =
    R"(usage: cfear_ros_node [ROS arguments, e.g. _preset:=cfear-3 __name:=radar_odometry]

CFEAR radar odometry on a live scan topic (ROS 1). Private parameters (rosparam, or _name:=value
on the command line):
  ~preset            cfear-1, cfear-2, cfear-3, cfear-3-p2d, cfear-ctf, cfear-ctf-s10 (default)
  ~config            a file of 'key = value' lines applied over the preset
  ~set               parameters applied last, "k=v,k=v", e.g. "max_keyframes=4,z_min=70"
  ~scan_topic        the sensor_msgs/Image scans (default /Navtech/Polar)
  ~range_resolution  metres per range bin (default 0.0438, the Oxford CTS350-X)
  ~layout            auto (default), oxford (11 metadata columns per row), plain (range bins)

Publishes /cfear/odometry (nav_msgs/Odometry), /tf (world -> navtech), /cfear/confidence
(std_msgs/Float64) per scan and /cfear/keyframe_map (sensor_msgs/PointCloud2, each new
keyframe's surface points in the world frame).
)";

const cfear::EnumNames<cfear::ImageLayout, 3> kLayoutNames{{
    {cfear::ImageLayout::kAuto, "auto"},
    {cfear::ImageLayout::kOxford, "oxford"},
    {cfear::ImageLayout::kPlain, "plain"},
}};

struct NodeSettings {
  cfear::OdometryConfig config;
  std::string scan_topic = "/Navtech/Polar";
  cfear::BagScanOptions scan;
};

// Reads the node's private parameters, refusing one of another type and any unknown one (a
// misspelt ~preset would otherwise run the default silently).
class PrivateParams {
 public:
  explicit PrivateParams(const ros::NodeHandle& node) : node_(node) {}

  std::string text(const std::string& name, const std::string& fallback) {
    known_.insert(name);
    if (!node_.hasParam(name)) return fallback;
    std::string value;
    if (!node_.getParam(name, value)) throw cfear::Error(where(name), "must be a string");
    return value;
  }

  double number(const std::string& name, double fallback) {
    known_.insert(name);
    if (!node_.hasParam(name)) return fallback;
    double value = 0;  // roscpp reads an integer parameter as a double too
    if (!node_.getParam(name, value)) throw cfear::Error(where(name), "must be a number");
    return value;
  }

  // Call after reading every parameter.
  void refuseUnknown() const {
    std::vector<std::string> names;
    ros::param::getParamNames(names);
    const std::string prefix = node_.getNamespace() + "/";
    for (const std::string& name : names) {
      if (name.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string own =
          name.substr(prefix.size(), name.find('/', prefix.size()) - prefix.size());
      if (!known_.count(own))
        throw cfear::Error(prefix + own, "unknown parameter (see cfear_ros_node --help)");
    }
  }

  std::string where(const std::string& name) const { return node_.resolveName(name); }

 private:
  const ros::NodeHandle& node_;
  std::set<std::string> known_;
};

NodeSettings settingsOf(const ros::NodeHandle& private_node) {
  PrivateParams params(private_node);
  NodeSettings settings;
  cfear::ConfigSources sources;
  sources.preset = params.text("preset", sources.preset);
  sources.config_file = params.text("config", "");
  sources.overrides = params.text("set", "");
  settings.scan_topic = params.text("scan_topic", settings.scan_topic);
  if (settings.scan_topic.empty()) throw cfear::Error(params.where("scan_topic"), "is empty");
  settings.scan.range_resolution_m =
      params.number("range_resolution", settings.scan.range_resolution_m);
  if (!(settings.scan.range_resolution_m > 0))  // polarScanFromImage checks the upper limit
    throw cfear::Error(params.where("range_resolution"), "must be positive (metres per bin)");
  const std::string layout = params.text("layout", "auto");
  const auto value = cfear::valueNamed(layout, kLayoutNames);
  if (!value)
    throw cfear::Error(params.where("layout"),
                       "'" + layout + "': expected " + cfear::nameList(kLayoutNames));
  settings.scan.layout = *value;
  params.refuseUnknown();
  std::vector<std::string> notices;
  settings.config = cfear::layeredConfig(sources, &notices);
  for (const auto& notice : notices) ROS_INFO("%s", notice.c_str());
  return settings;
}

// ---- between the ROS messages and ros_messages.h's plain structs ----

cfear::ImageMessage imageOf(const sensor_msgs::Image& msg) {
  cfear::ImageMessage image;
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

nav_msgs::Odometry odometryOf(const cfear::OdometryMessage& pose,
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

sensor_msgs::PointCloud2 cloudOf(const std::vector<cfear::SurfaceFeature>& world_features,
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
  for (const cfear::SurfaceFeature& f : world_features) {
    const float xyz[3] = {static_cast<float>(f.mean.x()), static_cast<float>(f.mean.y()), 0.0f};
    std::memcpy(out, xyz, sizeof xyz);
    out += sizeof xyz;
  }
  return msg;
}

// ---- the node ----

class OdometryNode {
 public:
  OdometryNode(ros::NodeHandle& node, NodeSettings settings)
      : settings_(std::move(settings)), odometry_(settings_.config) {
    odometry_.setKeyframeSink([this](const std::vector<cfear::SurfaceFeature>& world_features) {
      new_keyframe_ = world_features;
      have_new_keyframe_ = true;
    });
    odometry_pub_ = node.advertise<nav_msgs::Odometry>("/cfear/odometry", 10);
    tf_pub_ = node.advertise<tf2_msgs::TFMessage>("/tf", 10);
    confidence_pub_ = node.advertise<std_msgs::Float64>("/cfear/confidence", 10);
    map_pub_ = node.advertise<sensor_msgs::PointCloud2>("/cfear/keyframe_map", 10);
    // A scan is about 1.6 MB (400 x 3779 bytes for Oxford): a queue of a few seconds' scans.
    // When processing falls further behind, roscpp drops the oldest.
    scan_sub_ = node.subscribe(settings_.scan_topic, 16, &OdometryNode::onScan, this,
                               ros::TransportHints().tcpNoDelay());
    ROS_INFO("cfear_ros_node: %s on %s, publishing /cfear/odometry (%s -> %s)",
             settings_.config.preset.c_str(), scan_sub_.getTopic().c_str(), cfear::kWorldFrameId,
             cfear::kRadarFrameId);
  }

 private:
  void onScan(const sensor_msgs::ImageConstPtr& msg) {
    const std::string where =
        scan_sub_.getTopic() + " message " + std::to_string(scans_received_++);
    cfear::ScanReport report;
    try {
      const cfear::PolarScan scan = cfear::polarScanFromImage(imageOf(*msg), settings_.scan, where);
      have_new_keyframe_ = false;
      report = odometry_.process(scan);
    } catch (const cfear::Error& e) {
      // polarScanFromImage names `where`, RadarOdometry the scan: say which message it was.
      const std::string text = e.what();
      const std::string line =
          text.compare(0, where.size(), where) == 0 ? text : where + ": " + text;
      ROS_ERROR("%s (skipped)", line.c_str());
      return;
    }
    const cfear::OdometryMessage pose = cfear::odometryFromPose(
        odometry_.trajectory().back(), cfear::kWorldFrameId, cfear::kRadarFrameId);
    const nav_msgs::Odometry odometry = odometryOf(pose, report.covariance);
    odometry_pub_.publish(odometry);
    tf_pub_.publish(transformOf(odometry));
    std_msgs::Float64 confidence;
    confidence.data = report.confidence;
    confidence_pub_.publish(confidence);
    if (have_new_keyframe_) {
      std_msgs::Header header = odometry.header;
      header.frame_id = cfear::kWorldFrameId;
      map_pub_.publish(cloudOf(new_keyframe_, header));
    }
  }

  NodeSettings settings_;
  cfear::RadarOdometry odometry_;
  std::vector<cfear::SurfaceFeature> new_keyframe_;  // the sink's, published after the pose
  bool have_new_keyframe_ = false;
  std::size_t scans_received_ = 0;
  ros::Subscriber scan_sub_;
  ros::Publisher odometry_pub_, tf_pub_, confidence_pub_, map_pub_;
};

int run(int argc, char** argv) {
  // ROS's own arguments (remappings, _param:=value) are taken out first; nothing else is
  // accepted but --help and --version.
  std::vector<std::string> own;
  ros::removeROSArgs(argc, argv, own);
  std::vector<char*> own_argv;
  for (std::string& arg : own) own_argv.push_back(arg.data());
  const cfear::cli::Args args(static_cast<int>(own_argv.size()), own_argv.data(), kUsage, {}, {});
  if (args.helpShown()) return 0;
  if (!args.positional().empty())
    throw cfear::Error("", "unexpected argument '" + args.positional()[0] + "' (see --help)");

  ros::init(argc, argv, "cfear_ros_node");
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  OdometryNode odometry_node(node, settingsOf(private_node));
  ros::spin();  // until Ctrl-C or rosnode kill
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_ros_node", run, argc, argv); }
