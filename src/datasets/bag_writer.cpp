#include "cfear/datasets/bag_writer.h"

#include "cfear/error.h"
#include "cfear/io/atomic_file.h"
#include "datasets/bag_io.h"

namespace cfear {

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

void requireExtension(const std::string& path, const char* extension, const char* format) {
  if (!endsWith(path, extension))
    throw Error(path, std::string("a ") + format + " bag is written to a " + extension + " file");
}

}  // namespace

// The sink writes the temporary file, so it must be gone (closed) before the AtomicFile
// removes or renames that file: members are destroyed in reverse order.
struct BagWriter::Impl {
  explicit Impl(const std::string& path) : file(path) {}
  AtomicFile file;
  std::unique_ptr<detail::BagSink> sink;
  bool closed = false;
};

BagWriter::BagWriter(const std::string& path) {
  const bool ros1 = endsWith(path, ".bag");
  if (!ros1 && !endsWith(path, ".db3"))
    throw Error(path, "not a bag name (expected a ROS 1 .bag or a ROS 2 .db3 file)");
  impl_ = std::make_unique<Impl>(path);
  impl_->sink = ros1 ? detail::createRos1Sink(impl_->file.tempPath(), path)
                     : detail::createRos2Sink(impl_->file.tempPath(), path);
}

BagWriter::~BagWriter() = default;

const std::string& BagWriter::path() const { return impl_->file.finalPath(); }

void BagWriter::writeImage(const std::string& topic, std::int64_t time_ns,
                           const ImageMessage& image) {
  if (impl_->closed) throw Error(path(), "the bag is already committed");
  impl_->sink->image(topic, time_ns, image);
}

void BagWriter::writeOdometry(const std::string& topic, std::int64_t time_ns,
                              const OdometryMessage& odometry) {
  if (impl_->closed) throw Error(path(), "the bag is already committed");
  impl_->sink->odometry(topic, time_ns, odometry);
}

void BagWriter::writeTransform(const std::string& topic, std::int64_t time_ns,
                               const OdometryMessage& odometry) {
  if (impl_->closed) throw Error(path(), "the bag is already committed");
  impl_->sink->transform(topic, time_ns, odometry);
}

void BagWriter::commit() {
  if (impl_->closed) throw Error(path(), "the bag is already committed");
  impl_->closed = true;
  impl_->sink->close();
  impl_->sink.reset();
  impl_->file.commit();
}

namespace {

void writeSequence(BagWriter& bag, const ScanSequence& sequence, const BagWriteOptions& options) {
  const auto& gt = sequence.groundTruth();
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    const ImageMessage image = imageFromPolarScan(sequence.read(i));
    bag.writeImage(options.scan_topic, image.stamp_ns, image);
    if (gt && i < gt->size()) {
      const OdometryMessage pose =
          odometryFromPose((*gt)[i], options.world_frame, options.radar_frame);
      bag.writeOdometry(options.gt_topic, pose.stamp_ns, pose);
    }
  }
  bag.commit();
}

}  // namespace

void writeRos2Bag(const std::string& path, const ScanSequence& sequence,
                  const BagWriteOptions& options) {
  requireExtension(path, ".db3", "ROS 2");
  BagWriter bag(path);
  writeSequence(bag, sequence, options);
}

void writeRos1Bag(const std::string& path, const ScanSequence& sequence,
                  const BagWriteOptions& options) {
  requireExtension(path, ".bag", "ROS 1");
  BagWriter bag(path);
  writeSequence(bag, sequence, options);
}

void writeEstimateBag(const std::string& path, const Trajectory& estimate,
                      const EstimateBagOptions& options) {
  if (estimate.empty()) throw Error(path, "no poses to write");
  BagWriter bag(path);
  for (const StampedPose& p : estimate) {
    const OdometryMessage pose = odometryFromPose(p, options.world_frame, options.radar_frame);
    bag.writeOdometry(options.odometry_topic, pose.stamp_ns, pose);
    bag.writeTransform(options.tf_topic, pose.stamp_ns, pose);
  }
  bag.commit();
}

}  // namespace cfear
