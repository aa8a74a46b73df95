#pragma once
// The bytes of the ROS messages a radar bag holds, in the two wire formats bags use:
//   Wire::kCdr  ROS 2 (rosbag2's "cdr" serialization format): OMG CDR as XCDR1 defines it.
//               A 4-byte encapsulation header (0x00 0x00 big endian, 0x00 0x01 little
//               endian, then 2 option bytes), then the fields in order, each primitive
//               aligned to its own size (at most 8) counted from the end of that header;
//               a string is a uint32 length that counts its terminating NUL, then the bytes
//               and the NUL; a sequence is a uint32 count, then the elements. Up to 3 bytes
//               of padding may follow the message.
//   Wire::kRos1 ROS 1 (rosbag's records): little endian, no alignment; a string is a uint32
//               length without a NUL, then the bytes; std_msgs/Header starts with a uint32 seq
//               and its stamp is two uint32 (sec, nsec) where ROS 2 has an int32 sec.
// Every read is bounds-checked before it happens: a length or count larger than what is
// left of the buffer is refused before anything is allocated for it.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cfear/datasets/ros_messages.h"

namespace cfear::detail {

enum class Wire { kCdr, kRos1 };

// Decoders throw cfear::Error naming `where` (the bag, topic and message) for a truncated or
// malformed message: a length past the end, an unknown CDR encapsulation (only plain CDR,
// ids 0 and 1, is read), a string without its NUL, nanoseconds of 1e9 or more, bytes left
// over after the message.
ImageMessage decodeImage(const std::uint8_t* data, std::size_t size, Wire wire,
                         const std::string& where);
// nav_msgs/Odometry: the covariances and the twist are checked to be there, not kept.
OdometryMessage decodeOdometry(const std::uint8_t* data, std::size_t size, Wire wire,
                               const std::string& where);

// Encoders write CDR little endian. They throw cfear::Error naming `where` for a stamp the
// wire cannot hold (ROS 1: 0 to 2^32 s; ROS 2: -2^31 to 2^31 s) or a string or data of
// 2^32 bytes or more.
std::vector<std::uint8_t> encodeImage(const ImageMessage& image, Wire wire,
                                      const std::string& where);
// Covariances and twist written as zeros.
std::vector<std::uint8_t> encodeOdometry(const OdometryMessage& odometry, Wire wire,
                                         const std::string& where);
// tf2_msgs/TFMessage holding one geometry_msgs/TransformStamped: the odometry's header,
// child frame, position (as the translation) and orientation (as the rotation).
std::vector<std::uint8_t> encodeTransform(const OdometryMessage& odometry, Wire wire,
                                          const std::string& where);

}  // namespace cfear::detail
