// Fuzzes the decoders of the ROS messages in a bag (src/datasets/cdr.h): sensor_msgs/Image and
// nav_msgs/Odometry, as ROS 2's CDR (either byte order) and as ROS 1's serialization. Whatever
// decodes must encode and decode again to the same message (a round trip; the encoder writes
// little endian, so a big-endian input round-trips as a message, not as bytes), and a decoded
// image goes on to polarScanFromImage, whose refusals are cfear::Error too.
//   byte 0: bit 0 the wire (0 CDR, 1 ROS 1), bit 1 the message (0 Image, 1 Odometry)
//   the rest: the message's bytes
#include <cstdint>
#include <cstring>
#include <string>

#include "cfear/datasets/ros_messages.h"
#include "cfear/error.h"
#include "datasets/cdr.h"
#include "fuzz_support.h"

namespace {

using cfear::detail::Wire;

bool sameBits(const double* a, const double* b, std::size_t n) {
  return std::memcmp(a, b, n * sizeof(double)) == 0;
}

bool same(const cfear::ImageMessage& a, const cfear::ImageMessage& b) {
  return a.stamp_ns == b.stamp_ns && a.frame_id == b.frame_id && a.height == b.height &&
         a.width == b.width && a.encoding == b.encoding && a.is_bigendian == b.is_bigendian &&
         a.step == b.step && a.data == b.data;
}

bool same(const cfear::OdometryMessage& a, const cfear::OdometryMessage& b) {
  return a.stamp_ns == b.stamp_ns && a.frame_id == b.frame_id &&
         a.child_frame_id == b.child_frame_id && sameBits(a.position, b.position, 3) &&
         sameBits(a.orientation, b.orientation, 4);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const Wire wire = (data[0] & 1) ? Wire::kRos1 : Wire::kCdr;
  const bool odometry = (data[0] & 2) != 0;
  const std::uint8_t* bytes = data + 1;
  const std::size_t n = size - 1;
  const std::string where = "fuzz";
  if (odometry) {
    cfear::OdometryMessage m;
    try {
      m = cfear::detail::decodeOdometry(bytes, n, wire, where);
    } catch (const cfear::Error&) {
      return 0;
    }
    const auto again = cfear::detail::encodeOdometry(m, wire, where);
    if (!same(cfear::detail::decodeOdometry(again.data(), again.size(), wire, where), m))
      cfear::fuzz::fail("an Odometry message does not round-trip");
    return 0;
  }
  cfear::ImageMessage m;
  try {
    m = cfear::detail::decodeImage(bytes, n, wire, where);
  } catch (const cfear::Error&) {
    return 0;
  }
  const auto again = cfear::detail::encodeImage(m, wire, where);
  if (!same(cfear::detail::decodeImage(again.data(), again.size(), wire, where), m))
    cfear::fuzz::fail("an Image message does not round-trip");
  try {
    cfear::polarScanFromImage(m, {}, where);
  } catch (const cfear::Error&) {
    // A refused image (encoding, sizes, metadata): expected.
  }
  return 0;
}
