// The CDR inside a ROS 2 bag, built here by hand (an encoder independent of the library's,
// big and little endian) and put into a .db3 with SQLite: the library reads both byte orders,
// writes what the hand-built encoder writes, and refuses every malformed length, header and
// string in one line naming the bag, the topic and the message.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstring>

#include "cfear/datasets/bag_sequence.h"
#include "cfear/datasets/bag_writer.h"
#include "cfear/error.h"
#include "ros_bag_test_util.h"
#include "test_data.h"

namespace {

using cfear::test::errorOf;
using cfear::test::isOneLineErrorWith;

// XCDR1 by the book: primitives aligned to their size from the end of the 4-byte header.
struct Cdr {
  bool big_endian = false;
  std::vector<std::uint8_t> b;
  explicit Cdr(bool big) : big_endian(big), b{0, static_cast<std::uint8_t>(big ? 0 : 1), 0, 0} {}
  void align(std::size_t n) {
    while ((b.size() - 4) % n) b.push_back(0);
  }
  void put(std::uint64_t v, std::size_t n) {
    align(n);
    for (std::size_t i = 0; i < n; ++i)
      b.push_back(static_cast<std::uint8_t>(v >> (8 * (big_endian ? n - 1 - i : i))));
  }
  void u32(std::uint32_t v) { put(v, 4); }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    put(bits, 8);
  }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    b.insert(b.end(), s.begin(), s.end());
    b.push_back(0);
  }
};

std::vector<std::uint8_t> imageCdr(const cfear::ImageMessage& m, bool big_endian) {
  Cdr c(big_endian);
  c.u32(static_cast<std::uint32_t>(m.stamp_ns / 1000000000));
  c.u32(static_cast<std::uint32_t>(m.stamp_ns % 1000000000));
  c.str(m.frame_id);
  c.u32(m.height);
  c.u32(m.width);
  c.str(m.encoding);
  c.b.push_back(m.is_bigendian);
  c.u32(m.step);
  c.u32(static_cast<std::uint32_t>(m.data.size()));
  c.b.insert(c.b.end(), m.data.begin(), m.data.end());
  return c.b;
}

std::vector<std::uint8_t> odometryCdr(const cfear::OdometryMessage& m, bool big_endian) {
  Cdr c(big_endian);
  c.u32(static_cast<std::uint32_t>(m.stamp_ns / 1000000000));
  c.u32(static_cast<std::uint32_t>(m.stamp_ns % 1000000000));
  c.str(m.frame_id);
  c.str(m.child_frame_id);
  for (double v : m.position) c.f64(v);
  for (double v : m.orientation) c.f64(v);
  for (int i = 0; i < 36 + 6 + 36; ++i) c.f64(0);
  return c.b;
}

class Ros2Cdr : public ::testing::Test {
 protected:
  void SetUp() override {
    cfear::BagWriter bag(path_);
    for (int i = 0; i < 2; ++i) {
      const auto scan = cfear::test::syntheticScan(1600000000000000 + 250000 * i, 40, 8);
      images_.push_back(cfear::imageFromPolarScan(scan));
      bag.writeImage("/Navtech/Polar", images_.back().stamp_ns, images_.back());
      cfear::StampedPose pose{scan.timestamp_us, cfear::Se2{3.0 * i, 1.0, 0.2 * i}.matrix()};
      odometry_.push_back(cfear::odometryFromPose(pose, "world", "navtech"));
      bag.writeOdometry("/gt", odometry_.back().stamp_ns, odometry_.back());
    }
    bag.commit();
    ASSERT_EQ(sqlite3_open(path_.c_str(), &db_), SQLITE_OK);
  }
  void TearDown() override { sqlite3_close(db_); }

  // The statement's bound message: message `index` of `topic` in time order.
  static constexpr const char* kMessage =
      "(SELECT messages.id FROM messages JOIN topics ON topics.id = messages.topic_id "
      "WHERE topics.name = ?2 ORDER BY timestamp LIMIT 1 OFFSET ?3)";
  std::vector<std::uint8_t> data(const std::string& topic, int index) {
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(
        db_,
        (std::string("SELECT data FROM messages WHERE id = ") + kMessage + " AND ?1 IS NULL")
            .c_str(),
        -1, &s, nullptr);
    sqlite3_bind_null(s, 1);
    sqlite3_bind_text(s, 2, topic.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_int(s, 3, index);
    std::vector<std::uint8_t> out;
    if (sqlite3_step(s) == SQLITE_ROW) {
      const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(s, 0));
      out.assign(p, p + sqlite3_column_bytes(s, 0));
    }
    sqlite3_finalize(s);
    return out;
  }
  void replace(const std::string& topic, int index, const std::vector<std::uint8_t>& blob) {
    sqlite3_stmt* s = nullptr;
    ASSERT_EQ(
        sqlite3_prepare_v2(
            db_, (std::string("UPDATE messages SET data = ?1 WHERE id = ") + kMessage).c_str(), -1,
            &s, nullptr),
        SQLITE_OK);
    sqlite3_bind_blob(s, 1, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
    sqlite3_bind_text(s, 2, topic.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_int(s, 3, index);
    ASSERT_EQ(sqlite3_step(s), SQLITE_DONE);
    sqlite3_finalize(s);
  }
  std::string openError() const {
    return errorOf([&] {
      const auto seq = cfear::openBag(path_);
      for (std::size_t i = 0; i < seq->size(); ++i) seq->read(i);
    });
  }
  // Image message 1 with `spoil` applied to its hand-built CDR: the one-line error.
  std::string spoiledImage(const std::function<void(std::vector<std::uint8_t>&)>& spoil) {
    std::vector<std::uint8_t> blob = imageCdr(images_[1], false);
    spoil(blob);
    replace("/Navtech/Polar", 1, blob);
    return openError();
  }

  cfear::test::TempFolder dir_{"ros2_cdr"};
  std::string path_ = (dir_.path / "bag.db3").string();
  std::string where_ = path_ + " (topic /Navtech/Polar, message 1): CDR message: ";
  sqlite3* db_ = nullptr;
  std::vector<cfear::ImageMessage> images_;
  std::vector<cfear::OdometryMessage> odometry_;
};

TEST_F(Ros2Cdr, WriterWritesXcdr1LittleEndian) {
  EXPECT_TRUE(data("/Navtech/Polar", 1) == imageCdr(images_[1], false));
  EXPECT_TRUE(data("/gt", 0) == odometryCdr(odometry_[0], false));
  // Header, stamp, "world\0" with its length, 2 bytes to align the next length, "navtech\0"
  // with its length, then 85 doubles, which start 8-aligned (byte 28 after the header).
  EXPECT_EQ(data("/gt", 0).size(), 4u + 8 + (4 + 6) + 2 + (4 + 8) + 85 * 8);
}

TEST_F(Ros2Cdr, BigEndianReadsTheSame) {
  const auto before = cfear::openBag(path_);
  const cfear::PolarScan scan = before->read(1);
  const cfear::Trajectory gt = *before->groundTruth();
  replace("/Navtech/Polar", 1, imageCdr(images_[1], true));
  replace("/gt", 0, odometryCdr(odometry_[0], true));
  replace("/gt", 1, odometryCdr(odometry_[1], true));
  const auto after = cfear::openBag(path_);
  cfear::test::expectSameScan(after->read(1), scan, "big endian");
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ((*after->groundTruth())[i].pose, gt[i].pose);
  // Padding to 4 bytes after the message is allowed.
  auto padded = imageCdr(images_[1], false);
  padded.insert(padded.end(), {0, 0, 0});
  replace("/Navtech/Polar", 1, padded);
  cfear::test::expectSameScan(cfear::openBag(path_)->read(1), scan, "padded");
}

TEST_F(Ros2Cdr, BadLengthsAreErrorsNotAllocations) {
  const auto setU32 = [](std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
  };
  // Layout of image 1: header 4, sec 4, nanosec 4, frame_id 4 + 8 ("navtech\0"), height 4,
  // width 4, encoding 4 + 6 ("mono8\0"), is_bigendian 1, pad 1, step 4, data length 4.
  const std::size_t frame_id_length = 12, encoding_length = 32, data_length = 48;
  EXPECT_TRUE(isOneLineErrorWith(
      spoiledImage([&](auto& b) { setU32(b, data_length, 0xffffffffu); }),
      {where_, "data needs 4294967295 bytes at byte 52, but the message ends at byte 812"}));
  EXPECT_TRUE(isOneLineErrorWith(spoiledImage([&](auto& b) { setU32(b, data_length, 761); }),
                                 {where_, "data needs 761"}));
  EXPECT_TRUE(isOneLineErrorWith(spoiledImage([&](auto& b) { setU32(b, data_length, 700); }),
                                 {where_, "60 bytes follow the sensor_msgs/Image"}));
  EXPECT_TRUE(
      isOneLineErrorWith(spoiledImage([&](auto& b) { setU32(b, frame_id_length, 0x7fffffff); }),
                         {where_, "header.frame_id needs 2147483647 bytes"}));
  EXPECT_TRUE(isOneLineErrorWith(spoiledImage([&](auto& b) { setU32(b, encoding_length, 5); }),
                                 {where_, "encoding has no terminating NUL"}));
  EXPECT_TRUE(isOneLineErrorWith(spoiledImage([&](auto& b) { b.resize(b.size() / 2); }),
                                 {where_, "data needs 760 bytes"}));
  EXPECT_TRUE(isOneLineErrorWith(spoiledImage([&](auto& b) { b.resize(30); }),
                                 {where_, "width needs 4 bytes at byte 28"}));
  EXPECT_TRUE(isOneLineErrorWith(spoiledImage([&](auto& b) { b.resize(2); }),
                                 {where_, "CDR encapsulation header needs 4 bytes"}));
  EXPECT_TRUE(isOneLineErrorWith(spoiledImage([&](auto& b) { b[1] = 0x07; }),
                                 {where_, "encapsulation 0x0007 is not plain CDR"}));
  EXPECT_TRUE(isOneLineErrorWith(spoiledImage([&](auto& b) { setU32(b, 8, 1000000000); }),
                                 {where_, "1000000000 nanoseconds"}));
  // The Odometry's 78 doubles after the pose must all be there.
  replace("/Navtech/Polar", 1, imageCdr(images_[1], false));
  auto odometry = odometryCdr(odometry_[1], false);
  odometry.resize(odometry.size() - 8);
  replace("/gt", 1, odometry);
  EXPECT_TRUE(isOneLineErrorWith(openError(), {path_ + " (topic /gt, message 1): CDR message: ",
                                               "twist.covariance needs 8 bytes"}));
}

TEST_F(Ros2Cdr, OnlyCdrSerializationIsRead) {
  sqlite3_exec(db_, "UPDATE topics SET serialization_format = 'cdr2' WHERE name = '/gt'", nullptr,
               nullptr, nullptr);
  EXPECT_TRUE(isOneLineErrorWith(
      openError(), {path_ + ": topic /gt is serialized as 'cdr2'; only cdr is read"}));
}

TEST_F(Ros2Cdr, AnSqliteFileWithoutTheTablesIsNoBag) {
  sqlite3_exec(db_, "DROP TABLE topics", nullptr, nullptr, nullptr);
  EXPECT_TRUE(isOneLineErrorWith(
      openError(), {path_ + ": not a readable ROS 2 bag (SQLite: ", "no such table: topics"}));
}

}  // namespace
