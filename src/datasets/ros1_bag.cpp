// ROS 1 bags through Debian's rosbag_storage. Reading takes each message's serialized bytes
// from rosbag and decodes them with cdr.h's bounds-checked ROS 1 decoder (roscpp's own
// deserializer sizes a vector from its length field before it checks the buffer, so a corrupt
// length would be an allocation of up to 4 GB). Writing goes through the generated message
// types, so every connection carries the real types' names, md5sums and definitions, and
// rosbag, rviz and rqt_bag accept the bag.
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include <limits>
#include <map>
#include <mutex>

#include "cfear/datasets/bag_sequence.h"
#include "cfear/error.h"
#include "datasets/bag_io.h"
#include "datasets/cdr.h"

namespace cfear::detail {

namespace {

// The generated type's name and md5sum for each message type.
template <typename Message>
std::pair<std::string, std::string> rosType() {
  return {ros::message_traits::DataType<Message>::value(),
          ros::message_traits::MD5Sum<Message>::value()};
}

std::pair<std::string, std::string> rosType(RosType type) {
  switch (type) {
    case RosType::kImage:
      return rosType<sensor_msgs::Image>();
    case RosType::kOdometry:
      return rosType<nav_msgs::Odometry>();
    case RosType::kTransforms:
      return rosType<tf2_msgs::TFMessage>();
  }
  return {};
}

class Ros1Messages : public BagMessages {
 public:
  explicit Ros1Messages(const std::string& path) : path_(path) {
    try {
      bag_.open(path, rosbag::bagmode::Read);
      rosbag::View all(bag_);
      for (const rosbag::ConnectionInfo* c : all.getConnections()) {
        bool known = false;
        for (const BagTopic& t : topics_) known = known || (t.name == c->topic);
        if (!known) topics_.push_back({c->topic, c->datatype});
      }
    } catch (const std::exception& e) {
      throw Error(path, std::string("not a readable ROS 1 bag (rosbag: ") + e.what() + ")");
    }
  }

  std::vector<BagTopic> topics() const override { return topics_; }

  std::size_t select(const std::string& topic, RosType type) override {
    const auto [name, md5] = rosType(type);
    std::vector<rosbag::MessageInstance>& messages = selected_[topic];
    messages.clear();
    try {
      rosbag::View view(bag_, rosbag::TopicQuery(topic));
      for (const rosbag::ConnectionInfo* c : view.getConnections()) {
        if (c->datatype != name)
          throw Error(path_, "topic " + topic + " holds " + c->datatype + ", not " + name);
        if (c->md5sum != md5 && c->md5sum != "*")
          throw Error(path_, "topic " + topic + " holds " + name + " of md5sum " + c->md5sum +
                                 ", not the " + md5 + " of this build's " + name);
      }
      for (const rosbag::MessageInstance& m : view) messages.push_back(m);
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      throw Error(path_,
                  "topic " + topic + ": cannot index its messages (rosbag: " + e.what() + ")");
    }
    return messages.size();
  }

  ImageMessage image(const std::string& topic, std::size_t i,
                     const std::string& where) const override {
    const std::vector<std::uint8_t> bytes = serialized(topic, i, where);
    return decodeImage(bytes.data(), bytes.size(), Wire::kRos1, where);
  }

  OdometryMessage odometry(const std::string& topic, std::size_t i,
                           const std::string& where) const override {
    const std::vector<std::uint8_t> bytes = serialized(topic, i, where);
    return decodeOdometry(bytes.data(), bytes.size(), Wire::kRos1, where);
  }

 private:
  std::vector<std::uint8_t> serialized(const std::string& topic, std::size_t i,
                                       const std::string& where) const {
    const std::lock_guard<std::mutex> lock(mutex_);  // a rosbag::Bag reads from one file
    const rosbag::MessageInstance& m = selected_.at(topic).at(i);
    try {
      // The size is the record's, which rosbag has already read from the file.
      std::vector<std::uint8_t> bytes(m.size());
      ros::serialization::OStream stream(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
      m.write(stream);
      return bytes;
    } catch (const std::exception& e) {
      throw Error(where, std::string("cannot read the message (rosbag: ") + e.what() + ")");
    }
  }

  std::string path_;
  rosbag::Bag bag_;
  std::vector<BagTopic> topics_;
  std::map<std::string, std::vector<rosbag::MessageInstance>> selected_;
  mutable std::mutex mutex_;
};

ros::Time rosTime(std::int64_t t_ns, const std::string& where) {
  constexpr std::int64_t kNsPerS = 1000000000;
  // rosbag refuses record times below ros::TIME_MIN (1 ns); ROS 1 time is unsigned 32-bit s.
  if (t_ns < 1 || t_ns / kNsPerS > std::numeric_limits<std::uint32_t>::max())
    throw Error(where, "time " + std::to_string(t_ns) + " ns is outside what ROS 1 can hold " +
                           "(1 ns to 2^32 s after 1970)");
  return ros::Time(static_cast<std::uint32_t>(t_ns / kNsPerS),
                   static_cast<std::uint32_t>(t_ns % kNsPerS));
}

std_msgs::Header header(std::int64_t stamp_ns, const std::string& frame_id,
                        const std::string& where) {
  std_msgs::Header h;
  h.stamp = stamp_ns == 0 ? ros::Time() : rosTime(stamp_ns, where);
  h.frame_id = frame_id;
  return h;
}

class Ros1Sink : public BagSink {
 public:
  Ros1Sink(const std::string& file, const std::string& where) : where_(where) {
    guard([&] { bag_.open(file, rosbag::bagmode::Write); });
  }

  void image(const std::string& topic, std::int64_t time_ns, const ImageMessage& m) override {
    sensor_msgs::Image msg;
    msg.header = header(m.stamp_ns, m.frame_id, where_);
    msg.height = m.height;
    msg.width = m.width;
    msg.encoding = m.encoding;
    msg.is_bigendian = m.is_bigendian;
    msg.step = m.step;
    msg.data = m.data;
    write(topic, time_ns, msg);
  }

  void odometry(const std::string& topic, std::int64_t time_ns, const OdometryMessage& m) override {
    nav_msgs::Odometry msg;
    msg.header = header(m.stamp_ns, m.frame_id, where_);
    msg.child_frame_id = m.child_frame_id;
    auto& p = msg.pose.pose;
    p.position.x = m.position[0], p.position.y = m.position[1], p.position.z = m.position[2];
    p.orientation.x = m.orientation[0], p.orientation.y = m.orientation[1];
    p.orientation.z = m.orientation[2], p.orientation.w = m.orientation[3];
    write(topic, time_ns, msg);
  }

  void transform(const std::string& topic, std::int64_t time_ns,
                 const OdometryMessage& m) override {
    geometry_msgs::TransformStamped t;
    t.header = header(m.stamp_ns, m.frame_id, where_);
    t.child_frame_id = m.child_frame_id;
    t.transform.translation.x = m.position[0];
    t.transform.translation.y = m.position[1];
    t.transform.translation.z = m.position[2];
    t.transform.rotation.x = m.orientation[0], t.transform.rotation.y = m.orientation[1];
    t.transform.rotation.z = m.orientation[2], t.transform.rotation.w = m.orientation[3];
    tf2_msgs::TFMessage msg;
    msg.transforms.push_back(t);
    write(topic, time_ns, msg);
  }

  void close() override {
    guard([&] { bag_.close(); });
  }

 private:
  template <typename Message>
  void write(const std::string& topic, std::int64_t time_ns, const Message& msg) {
    const ros::Time time = rosTime(time_ns, where_);
    guard([&] { bag_.write(topic, time, msg); });
  }
  template <typename F>
  void guard(const F& f) {
    try {
      f();
    } catch (const std::exception& e) {
      throw Error(where_, std::string("cannot write the ROS 1 bag (rosbag: ") + e.what() + ")");
    }
  }

  std::string where_;
  rosbag::Bag bag_;
};

}  // namespace

std::unique_ptr<BagMessages> openRos1Messages(const std::string& bag_path) {
  return std::make_unique<Ros1Messages>(bag_path);
}

std::unique_ptr<BagSink> createRos1Sink(const std::string& file, const std::string& where) {
  return std::make_unique<Ros1Sink>(file, where);
}

}  // namespace cfear::detail

namespace cfear {
bool haveRos1Bags() { return true; }
}  // namespace cfear
