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
// the image does not say: ~scan_topic, ~dataset, ~range_resolution, ~layout. A bad parameter ends
// the node with one line and exit code 1; a scan that does not decode or whose stamp does not
// increase is skipped with one ROS_ERROR line naming the topic and the message.
#include <ros/ros.h>
#include <std_msgs/Float64.h>

#include <set>

#include "cfear/datasets/bag_sequence.h"
#include "cfear/datasets/ros_messages.h"
#include "cfear/enum_names.h"
#include "cfear/error.h"
#include "cfear/io/config_file.h"
#include "cfear/odometry/radar_odometry.h"
#include "cli_args.h"
#include "ros_node_messages.h"

namespace {

const char* kUsage =
    R"(usage: cfear_ros_node [ROS arguments, e.g. _preset:=cfear-3 __name:=radar_odometry]

CFEAR radar odometry on a live scan topic (ROS 1). Private parameters (rosparam, or _name:=value
on the command line):
  ~preset            cfear-1, cfear-2, cfear-3, cfear-3-p2d, cfear-ctf, cfear-ctf-s10 (default)
  ~config            a file of 'key = value' lines applied over the preset
  ~set               parameters applied last, "k=v,k=v", e.g. "max_keyframes=4,z_min=70"
  ~scan_topic        the sensor_msgs/Image scans (default /Navtech/Polar)
  ~dataset           oxford (default), boreas, mulran, radiate: whose radar it is (its
                     resolution, offset, spin and the preset's dataset values)
  ~range_resolution  metres per range bin (default: the dataset's; Oxford CTS350-X 0.0438)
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
  const std::string dataset = params.text("dataset", "oxford");
  try {
    sources.dataset = cfear::datasetKindFromName(dataset);
  } catch (const cfear::Error& e) {
    throw cfear::Error(params.where("dataset"), e.what());
  }
  if (sources.dataset == cfear::DatasetKind::kAuto || sources.dataset == cfear::DatasetKind::kBag)
    throw cfear::Error(params.where("dataset"), "'" + dataset +
                                                    "': name the radar's dataset (oxford, "
                                                    "boreas, mulran or radiate)");
  // A live radar records today: a Boreas CIR304-H after its 2021 resolution change.
  settings.scan = cfear::sensorScanOptions(
      sources.dataset, 0, static_cast<std::int64_t>(ros::WallTime::now().toNSec() / 1000));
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
      const cfear::PolarScan scan =
          cfear::polarScanFromImage(cfear::ros_node::imageOf(*msg), settings_.scan, where);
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
    const nav_msgs::Odometry odometry = cfear::ros_node::odometryOf(pose, report.covariance);
    odometry_pub_.publish(odometry);
    tf_pub_.publish(cfear::ros_node::transformOf(odometry));
    std_msgs::Float64 confidence;
    confidence.data = report.confidence;
    confidence_pub_.publish(confidence);
    if (have_new_keyframe_) {
      std_msgs::Header header = odometry.header;
      header.frame_id = cfear::kWorldFrameId;
      map_pub_.publish(cfear::ros_node::cloudOf(new_keyframe_, header));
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
