#pragma once
// What the bag sequence and the bag writers need from a bag file, whatever its format: the
// ROS 2 one (ros2_bag.cpp, SQLite + CDR) and the ROS 1 one (ros1_bag.cpp, Debian's
// rosbag_storage; ros1_bag_missing.cpp in a build without it).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cfear/datasets/ros_messages.h"

namespace cfear::detail {

// The message types a radar bag holds; each format has its own name for them.
enum class RosType { kImage, kOdometry, kTransforms };
std::string ros2TypeName(RosType type);  // "sensor_msgs/msg/Image", ...

struct BagTopic {
  std::string name;
  std::string type;  // as the bag names it
};
// "/a (sensor_msgs/msg/Image), /b (...)", or "none" for no topics: for the missing-topic error.
std::string listTopics(const std::vector<BagTopic>& topics);

// The messages of one bag. Errors are cfear::Error naming the bag (`where` for one message).
class BagMessages {
 public:
  virtual ~BagMessages() = default;
  virtual std::vector<BagTopic> topics() const = 0;
  bool hasTopic(const std::string& name) const;
  // Indexes the messages on `topic` in the bag's time order (ties in the order they were
  // written) and returns how many there are. The topic must exist; throws if it holds another
  // type than `type`.
  virtual std::size_t select(const std::string& topic, RosType type) = 0;
  // Message i of a selected topic, decoded; safe to call from several threads at once.
  virtual ImageMessage image(const std::string& topic, std::size_t i,
                             const std::string& where) const = 0;
  virtual OdometryMessage odometry(const std::string& topic, std::size_t i,
                                   const std::string& where) const = 0;
};

std::unique_ptr<BagMessages> openRos2Messages(const std::string& db3_path);
std::unique_ptr<BagMessages> openRos1Messages(const std::string& bag_path);

// A bag being written at `file` (a temporary name: the public writer renames it); errors name
// `where` (the final path). Messages go in with their record time, the time a recorder
// received them, which bags order by.
class BagSink {
 public:
  virtual ~BagSink() = default;
  virtual void image(const std::string& topic, std::int64_t time_ns, const ImageMessage& m) = 0;
  virtual void odometry(const std::string& topic, std::int64_t time_ns,
                        const OdometryMessage& m) = 0;
  // tf2_msgs/TFMessage with one transform: the odometry's frames and pose.
  virtual void transform(const std::string& topic, std::int64_t time_ns,
                         const OdometryMessage& m) = 0;
  // Finishes the file; nothing may be written after.
  virtual void close() = 0;
};

std::unique_ptr<BagSink> createRos2Sink(const std::string& file, const std::string& where);
std::unique_ptr<BagSink> createRos1Sink(const std::string& file, const std::string& where);

}  // namespace cfear::detail
