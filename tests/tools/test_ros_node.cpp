// cfear_ros_node on a private rosmaster (`rosmaster --core` on a free port, ROS_MASTER_URI set
// for the children only): the Oxford scans published one at a time give, message by message,
// the poses and confidences of an offline RadarOdometry run on the same scans; a scan that
// does not decode is one ROS_ERROR line and the node goes on; a bad parameter ends the node
// with one line. Skipped, saying so, without rosmaster or the data.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <netinet/in.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <signal.h>
#include <std_msgs/Float64.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <tf2_msgs/TFMessage.h>

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <thread>

#include "cfear/datasets/ros_messages.h"
#include "cfear/datasets/scan_sequence.h"
#include "cfear/io/config_file.h"
#include "cfear/odometry/radar_odometry.h"
#include "test_data.h"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The program on PATH, or "".
std::string onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const std::string candidate = folder + "/" + program;
    if (!folder.empty() && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// A port nobody listens on now (the kernel's pick).
int freePort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof address;
  if (s < 0 || ::bind(s, reinterpret_cast<sockaddr*>(&address), size) != 0 ||
      ::getsockname(s, reinterpret_cast<sockaddr*>(&address), &size) != 0)
    throw std::runtime_error("no free port");
  ::close(s);
  return ntohs(address.sin_port);
}

bool accepts(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  ::close(s);
  return ok;
}

// A program run with this environment but the ROS variables replaced by `ros_env`, its
// standard output and error in files. Stopped (SIGINT, then SIGKILL after 10 s) when destroyed,
// also when the test fails; and if the test process dies, the kernel sends it SIGTERM.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& ros_env,
               const std::string& log_stem)
      : out_(log_stem + ".out"), err_(log_stem + ".err") {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
      if (std::string(*e).compare(0, 4, "ROS_") != 0) env.push_back(*e);
    env.insert(env.end(), ros_env.begin(), ros_env.end());
    // Everything the child needs is made before fork: only async-signal-safe calls after it.
    std::vector<char*> args, envp;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    for (const std::string& e : env) envp.push_back(const_cast<char*>(e.c_str()));
    args.push_back(nullptr);
    envp.push_back(nullptr);
    const int out = ::open(out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      // A ctest started in the background of a script ignores SIGINT, and so would its
      // children: rosmaster (Python) would then not stop on it.
      ::signal(SIGINT, SIG_DFL);
      ::dup2(out, 1);
      ::dup2(err, 2);
      ::execve(args[0], args.data(), envp.data());
      ::_exit(127);
    }
    ::close(out);
    ::close(err);
  }
  ~ChildProcess() { stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool running() {
    if (pid_ <= 0) return false;
    if (::waitpid(pid_, &status_, WNOHANG) == pid_) pid_ = -1;
    return pid_ > 0;
  }
  // Waits for the exit (up to timeout_s); the exit code, or -1 if it is still running.
  int wait(double timeout_s) {
    const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (running() && Clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (running()) return -1;
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : 128 + WTERMSIG(status_);
  }
  // SIGINT (roscpp and rosmaster shut down on it), SIGKILL if it is still there after 10 s;
  // the exit code.
  int stop() {
    if (!running()) return pid_ < 0 && status_ != -1 ? wait(0) : -1;
    ::kill(pid_, SIGINT);
    const int code = wait(10);
    if (code != -1) return code;
    ::kill(pid_, SIGKILL);
    return wait(10);
  }
  std::string out() const { return slurp(out_); }
  std::string err() const { return slurp(err_); }

 private:
  std::string out_, err_;
  pid_t pid_ = -1;
  int status_ = -1;
};

// A rosmaster of this test's own, on a free port, with its log in `folder`.
class PrivateMaster {
 public:
  explicit PrivateMaster(const cfear::test::TempFolder& folder) : folder_(folder.str()) {
    const std::string rosmaster = onPath("rosmaster");
    if (rosmaster.empty()) {
      why_not_ = "rosmaster is not installed (Debian's python3-rosmaster): skipping";
      return;
    }
    port_ = freePort();
    master_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{rosmaster, "--core", "-p", std::to_string(port_)}, env(),
        folder_ + "/rosmaster");
    const auto until = Clock::now() + std::chrono::seconds(20);
    while (!accepts(port_) && master_->running() && Clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!accepts(port_))
      failure_ = "rosmaster did not start on port " + std::to_string(port_) + ": " + master_->err();
  }
  const std::string& whyNot() const { return why_not_; }  // non-empty: skip
  const std::string& failure() const { return failure_; }
  std::string uri() const { return "http://localhost:" + std::to_string(port_); }
  // The environment of the children: this master, and every ROS file in the test's folder.
  std::vector<std::string> env() const {
    return {"ROS_MASTER_URI=" + uri(), "ROS_HOSTNAME=localhost", "ROS_HOME=" + folder_,
            "ROS_LOG_DIR=" + folder_, "ROSCONSOLE_FORMAT=[${severity}] ${message}"};
  }
  std::unique_ptr<ChildProcess> startNode(const std::vector<std::string>& args,
                                          const std::string& log) const {
    std::vector<std::string> argv{std::string(CFEAR_TOOLS_DIR) + "/cfear_ros_node"};
    argv.insert(argv.end(), args.begin(), args.end());
    return std::make_unique<ChildProcess>(argv, env(), folder_ + "/" + log);
  }

 private:
  std::string folder_, why_not_, failure_;
  int port_ = 0;
  std::unique_ptr<ChildProcess> master_;
};

#define CFEAR_REQUIRE_MASTER(master)                                   \
  do {                                                                 \
    if (!(master).whyNot().empty()) GTEST_SKIP() << (master).whyNot(); \
    ASSERT_EQ((master).failure(), "");                                 \
  } while (0)

sensor_msgs::Image rosImage(const cfear::ImageMessage& image) {
  sensor_msgs::Image msg;
  msg.header.stamp.fromNSec(static_cast<std::uint64_t>(image.stamp_ns));
  msg.header.frame_id = image.frame_id;
  msg.height = image.height;
  msg.width = image.width;
  msg.encoding = image.encoding;
  msg.is_bigendian = image.is_bigendian;
  msg.step = image.step;
  msg.data = image.data;
  return msg;
}

// What the node publishes, as it arrives (roscpp's spinner thread).
struct Received {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<nav_msgs::Odometry> odometry;
  std::vector<double> confidence;
  std::vector<geometry_msgs::TransformStamped> transforms;
  std::vector<sensor_msgs::PointCloud2> clouds;

  template <typename F>
  void add(F&& f) {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      f();
    }
    changed.notify_all();
  }
  bool waitFor(const std::function<bool()>& done, double timeout_s) {
    std::unique_lock<std::mutex> lock(mutex);
    return changed.wait_for(lock, std::chrono::duration<double>(timeout_s), done);
  }
};

TEST(RosNode, PublishesTheOfflinePosesScanByScan) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  const cfear::test::TempFolder folder("ros_node");
  const PrivateMaster master(folder);
  CFEAR_REQUIRE_MASTER(master);
  const auto t0 = Clock::now();

  // The offline run, on the configuration the node is given.
  const auto sequence = cfear::openScanSequence(cfear::test::dataPath("oxford_tiny"));
  cfear::ConfigSources sources;
  sources.preset = "cfear-3";
  sources.overrides = "max_keyframes=4,keyframe_distance_m=2";
  cfear::RadarOdometry offline(cfear::layeredConfig(sources));
  offline.keepKeyframeMap(true);
  std::vector<cfear::PolarScan> scans;
  std::vector<cfear::ScanReport> reports;
  std::size_t keyframes = 0;
  for (std::size_t i = 0; i < sequence->size(); ++i) {
    scans.push_back(sequence->read(i));
    reports.push_back(offline.process(scans.back()));
    keyframes += reports.back().keyframe;
  }
  ASSERT_EQ(scans.size(), 11u);

  const auto node = master.startNode(
      {"_preset:=cfear-3", "_set:=max_keyframes=4,keyframe_distance_m=2", "__name:=cfear_test"},
      "node");
  ros::init(ros::M_string{{"__master", master.uri()}, {"__hostname", "localhost"}},
            "cfear_ros_node_test", ros::init_options::NoSigintHandler);
  Received received;
  {
    ros::NodeHandle handle;
    ros::AsyncSpinner spinner(1);
    spinner.start();
    const ros::Publisher scan_pub = handle.advertise<sensor_msgs::Image>("/Navtech/Polar", 16);
    const auto odometry_sub = handle.subscribe<nav_msgs::Odometry>(
        "/cfear/odometry", 64, [&](const nav_msgs::OdometryConstPtr& m) {
          received.add([&] { received.odometry.push_back(*m); });
        });
    const auto confidence_sub = handle.subscribe<std_msgs::Float64>(
        "/cfear/confidence", 64, [&](const std_msgs::Float64ConstPtr& m) {
          received.add([&] { received.confidence.push_back(m->data); });
        });
    const auto tf_sub =
        handle.subscribe<tf2_msgs::TFMessage>("/tf", 64, [&](const tf2_msgs::TFMessageConstPtr& m) {
          received.add([&] {
            received.transforms.insert(received.transforms.end(), m->transforms.begin(),
                                       m->transforms.end());
          });
        });
    const auto map_sub = handle.subscribe<sensor_msgs::PointCloud2>(
        "/cfear/keyframe_map", 64, [&](const sensor_msgs::PointCloud2ConstPtr& m) {
          received.add([&] { received.clouds.push_back(*m); });
        });
    // Connected both ways before the first scan: roscpp drops what it publishes before that.
    const auto until = Clock::now() + std::chrono::seconds(20);
    while ((scan_pub.getNumSubscribers() == 0 || odometry_sub.getNumPublishers() == 0 ||
            confidence_sub.getNumPublishers() == 0 || tf_sub.getNumPublishers() == 0 ||
            map_sub.getNumPublishers() == 0) &&
           node->running() && Clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_TRUE(node->running()) << "the node ended: " << node->err();
    ASSERT_GT(scan_pub.getNumSubscribers(), 0u) << node->err();

    // A scan that does not decode comes first: one error line, and the node goes on.
    cfear::ImageMessage bad = cfear::imageFromPolarScan(scans[0]);
    bad.encoding = "rgb8";
    scan_pub.publish(rosImage(bad));
    for (std::size_t i = 0; i < scans.size(); ++i) {
      scan_pub.publish(rosImage(cfear::imageFromPolarScan(scans[i])));
      ASSERT_TRUE(received.waitFor(
          [&] { return received.odometry.size() == i + 1 && received.confidence.size() == i + 1; },
          20))
          << "scan " << i << ": no odometry and confidence within 20 s\n"
          << node->err();
    }
    EXPECT_TRUE(received.waitFor(
        [&] {
          return received.transforms.size() == scans.size() && received.clouds.size() == keyframes;
        },
        5))
        << received.transforms.size() << " transforms, " << received.clouds.size()
        << " keyframe clouds";
    // A scan again (message 12): its stamp does not increase, so it is refused and skipped.
    scan_pub.publish(rosImage(cfear::imageFromPolarScan(scans[3])));
    const auto refused = Clock::now() + std::chrono::seconds(20);
    while (node->err().find("message 12") == std::string::npos && Clock::now() < refused)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    spinner.stop();
  }
  ros::shutdown();
  EXPECT_EQ(node->stop(), 0) << node->err();  // SIGINT: roscpp's clean shutdown

  for (std::size_t i = 0; i < scans.size(); ++i) {
    SCOPED_TRACE("scan " + std::to_string(i));
    const cfear::OdometryMessage expected = cfear::odometryFromPose(
        offline.trajectory()[i], cfear::kWorldFrameId, cfear::kRadarFrameId);
    const nav_msgs::Odometry& got = received.odometry[i];
    EXPECT_EQ(static_cast<std::int64_t>(got.header.stamp.toNSec()), expected.stamp_ns);
    EXPECT_EQ(got.header.frame_id, "world");
    EXPECT_EQ(got.child_frame_id, "navtech");
    // Doubles on the wire: equal to the last bit.
    EXPECT_EQ(got.pose.pose.position.x, expected.position[0]);
    EXPECT_EQ(got.pose.pose.position.y, expected.position[1]);
    EXPECT_EQ(got.pose.pose.position.z, expected.position[2]);
    EXPECT_EQ(got.pose.pose.orientation.x, expected.orientation[0]);
    EXPECT_EQ(got.pose.pose.orientation.y, expected.orientation[1]);
    EXPECT_EQ(got.pose.pose.orientation.z, expected.orientation[2]);
    EXPECT_EQ(got.pose.pose.orientation.w, expected.orientation[3]);
    EXPECT_EQ(got.pose.covariance[0], reports[i].covariance(0, 0));
    EXPECT_EQ(got.pose.covariance[35], reports[i].covariance(2, 2));
    EXPECT_EQ(received.confidence[i], reports[i].confidence);
    const geometry_msgs::TransformStamped& tf = received.transforms[i];
    EXPECT_EQ(tf.header.stamp, got.header.stamp);
    EXPECT_EQ(tf.header.frame_id, "world");
    EXPECT_EQ(tf.child_frame_id, "navtech");
    EXPECT_EQ(tf.transform.translation.x, expected.position[0]);
    EXPECT_EQ(tf.transform.translation.y, expected.position[1]);
    EXPECT_EQ(tf.transform.rotation.z, expected.orientation[2]);
    EXPECT_EQ(tf.transform.rotation.w, expected.orientation[3]);
  }
  // Each keyframe's surface points in the world frame: x, y, z float32, packed; together,
  // the offline keyframe map.
  std::size_t point = 0;
  const std::vector<cfear::SurfaceFeature>& map = offline.keyframeMap();
  for (const sensor_msgs::PointCloud2& cloud : received.clouds) {
    EXPECT_EQ(cloud.header.frame_id, "world");
    ASSERT_EQ(cloud.fields.size(), 3u);
    for (std::size_t f = 0; f < 3; ++f) {
      EXPECT_EQ(cloud.fields[f].name, std::string(1, "xyz"[f]));
      EXPECT_EQ(cloud.fields[f].offset, 4 * f);
      EXPECT_EQ(cloud.fields[f].datatype, sensor_msgs::PointField::FLOAT32);
    }
    EXPECT_EQ(cloud.point_step, 12u);
    EXPECT_GT(cloud.width, 0u);
    ASSERT_EQ(cloud.data.size(), 12u * cloud.width);
    for (std::size_t j = 0; j < cloud.width; ++j, ++point) {
      float xyz[3];
      std::memcpy(xyz, cloud.data.data() + 12 * j, sizeof xyz);
      ASSERT_LT(point, map.size());
      EXPECT_EQ(xyz[0], static_cast<float>(map[point].mean.x()));
      EXPECT_EQ(xyz[1], static_cast<float>(map[point].mean.y()));
      EXPECT_EQ(xyz[2], 0.0f);
    }
  }
  EXPECT_EQ(point, map.size());
  EXPECT_GT(received.odometry.back().pose.pose.position.x, 15.0);  // 19.4 m driven

  EXPECT_EQ(received.odometry.size(), scans.size());  // none for the refused scan
  // The two bad scans: a line each, naming the topic and the message, skipped.
  const std::string err = node->err();
  std::size_t lines = 0;
  for (std::size_t p = 0; (p = err.find('\n', p)) != std::string::npos; ++p) ++lines;
  EXPECT_EQ(lines, 2u) << err;
  EXPECT_NE(err.find("[ERROR] /Navtech/Polar message 0: image encoding is 'rgb8'"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("[ERROR] /Navtech/Polar message 12: " + scans[3].name + ": scan timestamp " +
                     std::to_string(scans[3].timestamp_us) + " does not increase"),
            std::string::npos)
      << err;
  std::size_t skipped = 0;
  for (std::size_t p = 0; (p = err.find("(skipped)", p)) != std::string::npos; ++p) ++skipped;
  EXPECT_EQ(skipped, 2u) << err;
  std::printf("node test: %.1f s (%zu scans, %zu keyframes)\n",
              std::chrono::duration<double>(Clock::now() - t0).count(), scans.size(), keyframes);
}

TEST(RosNode, BadParametersEndTheNodeWithOneLine) {
  const cfear::test::TempFolder folder("ros_node_bad");
  const PrivateMaster master(folder);
  CFEAR_REQUIRE_MASTER(master);
  const struct {
    const char* arg;
    const char* says;
  } cases[] = {
      {"_preset:=cfear-9", "cfear-9"},
      {"_set:=max_keyframes=0", "max_keyframes"},
      {"_layout:=diagonal", "/layout: 'diagonal': expected auto, oxford or plain"},
      {"_range_resolution:=-1", "/range_resolution: must be positive"},
      {"_range_resolution:=wide", "/range_resolution: must be a number"},
      {"_presett:=cfear-3", "/presett: unknown parameter"},
      {"_dataset:=kitti", "/dataset: unknown dataset 'kitti'"},
      {"_dataset:=auto", "/dataset: 'auto': name the radar's dataset"},
  };
  int n = 0;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.arg);
    // A name of its own each time: the master keeps a node's parameters after it ends.
    const std::string name = "cfear_bad" + std::to_string(n++);
    const auto node = master.startNode({c.arg, "__name:=" + name}, name);
    ASSERT_EQ(node->wait(20), 1) << node->err();
    const std::string err = node->err();
    EXPECT_EQ(err.rfind("cfear_ros_node: error: ", 0), 0u) << err;
    EXPECT_NE(err.find(c.says), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << err;  // one line
  }
}

}  // namespace
