#include "cfear/io/surface_pcd_stream.h"

#include <cerrno>
#include <cstring>

#include "cfear/error.h"

namespace cfear {

namespace {

constexpr int kFloatsPerPoint = 13;
constexpr int kCountDigits = 12;  // up to 10^12 points: far beyond any drive

// PCL's readers parse WIDTH and POINTS as decimal integers, so zero padding is accepted.
std::string header(std::size_t points) {
  char counts[128];
  std::snprintf(counts, sizeof counts,
                "WIDTH %0*zu\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                "POINTS %0*zu\n",
                kCountDigits, points, kCountDigits, points);
  return std::string(
             "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
             "FIELDS x y z normal_x normal_y normal_z cov num_points planarity "
             "intensity\nSIZE 4 4 4 4 4 4 4 4 4 4\nTYPE F F F F F F F F F F\n"
             "COUNT 1 1 1 1 1 1 4 1 1 1\n") +
         counts + "DATA binary\n";
}

}  // namespace

SurfacePcdStream::SurfacePcdStream(std::string path) : path_(std::move(path)) {
  file_ = std::fopen(path_.c_str(), "wb");
  if (!file_) throw Error(path_, std::string("cannot create file (") + std::strerror(errno) + ")");
  const std::string h = header(0);
  if (std::fwrite(h.data(), 1, h.size(), file_) != h.size()) fail("write failed");
}

SurfacePcdStream::~SurfacePcdStream() {
  if (file_) std::fclose(file_);
}

void SurfacePcdStream::fail(const std::string& what) {
  const std::string reason = errno ? std::string(" (") + std::strerror(errno) + ")" : "";
  if (file_) std::fclose(file_);
  file_ = nullptr;
  throw Error(path_, what + reason);
}

void SurfacePcdStream::append(const std::vector<SurfaceFeature>& features) {
  if (!file_) throw Error(path_, "the keyframe map file is already closed");
  record_.resize(features.size() * kFloatsPerPoint);
  float* r = record_.data();
  for (const SurfaceFeature& f : features) {
    const float values[kFloatsPerPoint] = {static_cast<float>(f.mean.x()),
                                           static_cast<float>(f.mean.y()),
                                           0.0f,
                                           static_cast<float>(f.normal.x()),
                                           static_cast<float>(f.normal.y()),
                                           0.0f,
                                           static_cast<float>(f.covariance(0, 0)),
                                           static_cast<float>(f.covariance(0, 1)),
                                           static_cast<float>(f.covariance(1, 0)),
                                           static_cast<float>(f.covariance(1, 1)),
                                           static_cast<float>(f.num_points),
                                           static_cast<float>(f.planarity),
                                           static_cast<float>(f.mean_intensity)};
    std::memcpy(r, values, sizeof values);
    r += kFloatsPerPoint;
  }
  errno = 0;
  if (std::fwrite(record_.data(), sizeof(float), record_.size(), file_) != record_.size())
    fail("write failed (disk full?)");
  points_ += features.size();
}

void SurfacePcdStream::close() {
  if (!file_) throw Error(path_, "the keyframe map file is already closed");
  errno = 0;
  const std::string h = header(points_);
  if (std::fflush(file_) != 0 || std::fseek(file_, 0, SEEK_SET) != 0 ||
      std::fwrite(h.data(), 1, h.size(), file_) != h.size() || std::fflush(file_) != 0)
    fail("write failed (disk full?)");
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) {
    file_ = nullptr;
    throw Error(path_, std::string("write failed at close (") + std::strerror(errno) + ")");
  }
}

}  // namespace cfear
