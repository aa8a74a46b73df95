#include "datasets/cdr.h"

#include <cstring>
#include <limits>

#include "cfear/error.h"

namespace cfear::detail {

namespace {

constexpr std::size_t kEncapsulationBytes = 4;
constexpr std::size_t kMaxTrailingPadding = 3;  // CDR pads a message to 4 bytes at most
constexpr std::int64_t kNsPerS = 1000000000;

class WireReader {
 public:
  WireReader(const std::uint8_t* data, std::size_t size, Wire wire, const std::string& where)
      : data_(data), size_(size), wire_(wire), where_(where) {
    if (wire_ != Wire::kCdr) return;
    need(kEncapsulationBytes, "CDR encapsulation header");
    // XCDR1 ids: 0x0000 CDR big endian, 0x0001 CDR little endian; the parameter-list and
    // XCDR2 ids (0x0002 and up) lay fields out differently and are not what rosbag2 writes.
    if (data_[0] != 0 || data_[1] > 1)
      fail("CDR encapsulation 0x" + hex(data_[0]) + hex(data_[1]) +
           " is not plain CDR (0x0000 big endian or 0x0001 little endian)");
    big_endian_ = data_[1] == 0;
    pos_ = base_ = kEncapsulationBytes;
  }

  std::uint8_t u8(const char* what) {
    need(1, what);
    return data_[pos_++];
  }
  std::uint32_t u32(const char* what) { return static_cast<std::uint32_t>(number(4, what)); }
  std::int32_t i32(const char* what) { return static_cast<std::int32_t>(u32(what)); }
  double f64(const char* what) {
    const std::uint64_t bits = number(8, what);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::string str(const char* what) {
    const std::uint32_t length = u32(what);
    if (length == 0) return {};  // some CDR writers give an empty string no NUL
    need(length, what);
    const char* chars = reinterpret_cast<const char*>(data_ + pos_);
    pos_ += length;
    if (wire_ == Wire::kRos1) return std::string(chars, length);
    if (chars[length - 1] != '\0') fail(std::string(what) + " has no terminating NUL");
    return std::string(chars, length - 1);
  }
  // `count` bytes, checked to be there before the caller allocates anything for them.
  const std::uint8_t* bytes(std::size_t count, const char* what) {
    need(count, what);
    const std::uint8_t* p = data_ + pos_;
    pos_ += count;
    return p;
  }
  std::int64_t stamp_ns() {
    std::int64_t sec = 0;
    if (wire_ == Wire::kRos1) {
      u32("header.seq");
      sec = u32("header.stamp.sec");
    } else {
      sec = i32("header.stamp.sec");
    }
    const std::uint32_t nsec = u32("header.stamp.nanosec");
    if (nsec >= kNsPerS)
      fail("header stamp has " + std::to_string(nsec) + " nanoseconds (must be below 1e9)");
    return sec * kNsPerS + nsec;
  }
  void finish(const char* message) {
    const std::size_t left = size_ - pos_;
    if (left > (wire_ == Wire::kCdr ? kMaxTrailingPadding : 0))
      fail(std::to_string(left) + " bytes follow the " + message + " (a " + std::to_string(pos_) +
           "-byte message in " + std::to_string(size_) + " bytes)");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(where_, std::string(wire_ == Wire::kCdr ? "CDR" : "ROS 1") + " message: " + what);
  }

 private:
  static std::string hex(std::uint8_t b) {
    const char* digits = "0123456789abcdef";
    return {digits[b >> 4], digits[b & 15]};
  }
  void need(std::size_t count, const char* what) const {
    if (count > size_ - pos_)
      fail(std::string(what) + " needs " + std::to_string(count) + " bytes at byte " +
           std::to_string(pos_) + ", but the message ends at byte " + std::to_string(size_));
  }
  std::uint64_t number(std::size_t width, const char* what) {
    if (wire_ == Wire::kCdr) {
      const std::size_t misalignment = (pos_ - base_) % width;
      if (misalignment) {
        need(width - misalignment, what);
        pos_ += width - misalignment;
      }
    }
    need(width, what);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < width; ++i) {
      const std::uint8_t b = data_[pos_ + (big_endian_ ? i : width - 1 - i)];
      v = (v << 8) | b;
    }
    pos_ += width;
    return v;
  }

  const std::uint8_t* data_;
  std::size_t size_;
  Wire wire_;
  const std::string& where_;
  std::size_t pos_ = 0, base_ = 0;
  bool big_endian_ = false;
};

class WireWriter {
 public:
  WireWriter(Wire wire, const std::string& where) : wire_(wire), where_(where) {
    if (wire_ == Wire::kCdr) out_ = {0x00, 0x01, 0x00, 0x00};  // CDR little endian
    base_ = out_.size();
  }
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u32(std::uint32_t v) { number(v, 4); }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    number(bits, 8);
  }
  void str(const std::string& s, const char* what) {
    const bool nul = wire_ == Wire::kCdr;
    u32(length(s.size() + (nul ? 1 : 0), what));
    out_.insert(out_.end(), s.begin(), s.end());
    if (nul) out_.push_back(0);
  }
  void bytes(const std::vector<std::uint8_t>& b, const char* what) {
    u32(length(b.size(), what));
    out_.insert(out_.end(), b.begin(), b.end());
  }
  void header(std::int64_t stamp_ns, const std::string& frame_id) {
    std::int64_t sec = stamp_ns / kNsPerS, nsec = stamp_ns % kNsPerS;
    if (nsec < 0) sec -= 1, nsec += kNsPerS;
    const bool ros1 = wire_ == Wire::kRos1;
    const std::int64_t lo = ros1 ? 0 : std::numeric_limits<std::int32_t>::min();
    const std::int64_t hi =
        ros1 ? std::numeric_limits<std::uint32_t>::max() : std::numeric_limits<std::int32_t>::max();
    if (sec < lo || sec > hi)
      throw Error(where_, "stamp " + std::to_string(stamp_ns) + " ns is outside what a " +
                              (ros1 ? "ROS 1" : "ROS 2") + " header can hold");
    if (ros1) u32(0);  // seq: nothing counts messages here
    u32(static_cast<std::uint32_t>(sec));
    u32(static_cast<std::uint32_t>(nsec));
    str(frame_id, "header.frame_id");
  }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  std::uint32_t length(std::size_t n, const char* what) const {
    if (n > std::numeric_limits<std::uint32_t>::max())
      throw Error(where_, std::string(what) + " of " + std::to_string(n) +
                              " bytes is more than a ROS message can hold");
    return static_cast<std::uint32_t>(n);
  }
  void number(std::uint64_t v, std::size_t width) {
    if (wire_ == Wire::kCdr)
      while ((out_.size() - base_) % width) out_.push_back(0);
    for (std::size_t i = 0; i < width; ++i, v >>= 8) out_.push_back(v & 0xff);
  }

  Wire wire_;
  const std::string& where_;
  std::vector<std::uint8_t> out_;
  std::size_t base_ = 0;
};

void writePose(WireWriter& w, const OdometryMessage& m) {
  for (double v : m.position) w.f64(v);
  for (double v : m.orientation) w.f64(v);
}

}  // namespace

ImageMessage decodeImage(const std::uint8_t* data, std::size_t size, Wire wire,
                         const std::string& where) {
  WireReader r(data, size, wire, where);
  ImageMessage m;
  m.stamp_ns = r.stamp_ns();
  m.frame_id = r.str("header.frame_id");
  m.height = r.u32("height");
  m.width = r.u32("width");
  m.encoding = r.str("encoding");
  m.is_bigendian = r.u8("is_bigendian");
  m.step = r.u32("step");
  const std::uint32_t count = r.u32("data length");
  const std::uint8_t* pixels = r.bytes(count, "data");
  m.data.assign(pixels, pixels + count);
  r.finish("sensor_msgs/Image");
  return m;
}

OdometryMessage decodeOdometry(const std::uint8_t* data, std::size_t size, Wire wire,
                               const std::string& where) {
  WireReader r(data, size, wire, where);
  OdometryMessage m;
  m.stamp_ns = r.stamp_ns();
  m.frame_id = r.str("header.frame_id");
  m.child_frame_id = r.str("child_frame_id");
  for (double& v : m.position) v = r.f64("pose.pose.position");
  for (double& v : m.orientation) v = r.f64("pose.pose.orientation");
  for (int i = 0; i < 36; ++i) r.f64("pose.covariance");
  for (int i = 0; i < 6; ++i) r.f64("twist.twist");
  for (int i = 0; i < 36; ++i) r.f64("twist.covariance");
  r.finish("nav_msgs/Odometry");
  return m;
}

std::vector<std::uint8_t> encodeImage(const ImageMessage& image, Wire wire,
                                      const std::string& where) {
  WireWriter w(wire, where);
  w.header(image.stamp_ns, image.frame_id);
  w.u32(image.height);
  w.u32(image.width);
  w.str(image.encoding, "encoding");
  w.u8(image.is_bigendian);
  w.u32(image.step);
  w.bytes(image.data, "data");
  return w.take();
}

std::vector<std::uint8_t> encodeOdometry(const OdometryMessage& odometry, Wire wire,
                                         const std::string& where) {
  WireWriter w(wire, where);
  w.header(odometry.stamp_ns, odometry.frame_id);
  w.str(odometry.child_frame_id, "child_frame_id");
  writePose(w, odometry);
  for (int i = 0; i < 36 + 6 + 36; ++i) w.f64(0.0);  // pose covariance, twist, its covariance
  return w.take();
}

std::vector<std::uint8_t> encodeTransform(const OdometryMessage& odometry, Wire wire,
                                          const std::string& where) {
  WireWriter w(wire, where);
  w.u32(1);  // transforms: one TransformStamped
  w.header(odometry.stamp_ns, odometry.frame_id);
  w.str(odometry.child_frame_id, "child_frame_id");
  writePose(w, odometry);
  return w.take();
}

}  // namespace cfear::detail
