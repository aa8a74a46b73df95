#include "cfear/io/trajectory_io.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cfear/enum_names.h"
#include "cfear/error.h"
#include "cfear/io/atomic_file.h"
#include "cfear/io/input_file.h"
#include "cfear/timestamp.h"

namespace cfear {

namespace {
constexpr EnumNames<TrajectoryFormat, 3> kFormatNames{{{TrajectoryFormat::kKitti, "kitti"},
                                                       {TrajectoryFormat::kTum, "tum"},
                                                       {TrajectoryFormat::kBoreas, "boreas"}}};
}  // namespace

TrajectoryFormat trajectoryFormatFromName(const std::string& name) {
  if (const auto format = valueNamed(name, kFormatNames)) return *format;
  throw Error("",
              "unknown trajectory format '" + name + "' (expected " + nameList(kFormatNames) + ")");
}

std::string trajectoryFormatName(TrajectoryFormat format) {
  return nameOf(format, kFormatNames, "kitti");
}

std::string trajectoryFileSuffix(TrajectoryFormat format) {
  return format == TrajectoryFormat::kTum ? ".tum" : ".txt";
}

namespace {

// %.17g round-trips every double exactly through strtod.
void putNumber(std::ostream& out, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  out << buffer;
}

void putTopRows(std::ostream& out, const Eigen::Matrix4d& T) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      if (r + c > 0) out << ' ';
      putNumber(out, T(r, c));
    }
}

// Parses all whitespace-separated numbers of a line; false on any token that is not a
// finite number.
bool parseNumbers(const std::string& line, std::vector<double>& values, std::string& bad) {
  values.clear();
  std::istringstream tokens(line);
  std::string token;
  while (tokens >> token) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || end != token.c_str() + token.size() ||
        !std::isfinite(v)) {  // underflow is finite
      bad = token;
      return false;
    }
    values.push_back(v);
  }
  return true;
}

Eigen::Matrix4d matrixFromTopRows(const double* v) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) T(r, c) = v[4 * r + c];
  return T;
}

// TUM stamps are seconds with a fraction. Parsed as decimal text, digit by digit, they give
// the microseconds exactly (through a double, "4453963699.149100" is 1 us late); exponent
// notation falls back to the double. Returns false when the token is not such a number.
bool parseSecondsAsMicroseconds(const std::string& token, double as_double, std::int64_t& us) {
  std::size_t i = token[0] == '-' || token[0] == '+' ? 1 : 0;
  const bool negative = token[0] == '-';
  if (token.find_first_of("eExXnN", i) != std::string::npos) {
    if (!(std::abs(as_double) * 1e6 <= static_cast<double>(kMaxAbsTimestamp_us))) return false;
    us = std::llround(as_double * 1e6);
    return true;
  }
  std::int64_t whole = 0, fraction = 0;
  int fraction_digits = 0;
  bool round_up = false;
  for (; i < token.size() && token[i] != '.'; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(token[i]))) return false;
    whole = whole * 10 + (token[i] - '0');
    if (whole > kMaxAbsTimestamp_us / 1000000) return false;
  }
  if (i < token.size()) ++i;  // the '.'
  for (; i < token.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(token[i]))) return false;
    if (fraction_digits < 6)
      fraction = fraction * 10 + (token[i] - '0');
    else if (fraction_digits == 6)
      round_up = token[i] >= '5';  // half away from zero, as llround
    ++fraction_digits;
  }
  for (; fraction_digits < 6; ++fraction_digits) fraction *= 10;
  const std::int64_t magnitude = whole * 1000000 + fraction + (round_up ? 1 : 0);
  us = negative ? -magnitude : magnitude;
  return isPlausibleTimestamp_us(us);
}

std::int64_t parseMicroseconds(const std::string& token) {
  char* end = nullptr;
  errno = 0;
  const long long us = std::strtoll(token.c_str(), &end, 10);
  if (end == token.c_str() || end != token.c_str() + token.size() || errno == ERANGE) return -1;
  return us;
}

}  // namespace

TrajectoryFormat detectTrajectoryFormat(const std::string& path) {
  std::ifstream in = openInputFile(path, "trajectory file");
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream tokens(line);
    int n = 0;
    for (std::string t; tokens >> t;) ++n;
    if (n == 12) return TrajectoryFormat::kKitti;
    if (n == 13) return TrajectoryFormat::kBoreas;
    if (n == 8) return TrajectoryFormat::kTum;
    throw Error(path, "not a trajectory: " + std::to_string(n) +
                          " numbers on a line (KITTI 12, Boreas 13, TUM 8)");
  }
  throw Error(path, "empty trajectory file");
}

void writeTrajectory(const std::string& path, const Trajectory& trajectory,
                     TrajectoryFormat format) {
  // Only what readTrajectory reads back: a file of "inf", a scaled rotation or stamps that do
  // not increase would be refused there at best, or be read as something else. So would an
  // empty file ("empty trajectory file"): the error belongs to the writer, not the reader.
  if (trajectory.empty()) throw Error(path, "no poses: not written");
  if (trajectory.size() > kMaxTrajectoryPoses)
    throw Error(path, std::to_string(trajectory.size()) + " poses, over the limit of " +
                          std::to_string(kMaxTrajectoryPoses) + ": not written");
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const std::string what = "pose " + std::to_string(i);
    const Eigen::Matrix4d& T = trajectory[i].pose;
    if (!T.allFinite()) throw Error(path, what + " holds a NaN or infinite entry: not written");
    if (!(T.topRightCorner<3, 1>().norm() <= kMaxPoseTranslation_m))
      throw Error(path, what + " lies over 1e8 m from the origin: not written");
    // What the file will hold: a Boreas file holds the inverse. A rounded rotation the reader
    // took (within the tolerance) can have an inverse just outside it, and the reader reads the
    // file's matrix, so that is the one to check (a fuzz finding).
    requireRigid(format == TrajectoryFormat::kBoreas ? Eigen::Matrix4d(T.inverse()) : T,
                 path + ": " + what);
    if (format == TrajectoryFormat::kKitti) continue;  // no stamps
    const std::int64_t t = trajectory[i].timestamp_us;
    if (!isPlausibleTimestamp_us(t) || (format == TrajectoryFormat::kBoreas && t < 0))
      throw Error(path, what + " has timestamp " + std::to_string(t) +
                            " us, outside what the format holds: not written");
    if (i > 0 && t <= trajectory[i - 1].timestamp_us)
      throw Error(
          path, what + "'s timestamp " + std::to_string(t) + " us does not increase: not written");
  }
  writeTextFileAtomically(path, [&](std::ostream& out) {
    for (const auto& p : trajectory) {
      switch (format) {
        case TrajectoryFormat::kKitti:
          putTopRows(out, p.pose);
          break;
        case TrajectoryFormat::kBoreas:
          out << p.timestamp_us << ' ';
          putTopRows(out,
                     Eigen::Matrix4d(
                         p.pose.inverse()));  // general inverse: exact for rounded rotations too
          break;
        case TrajectoryFormat::kTum: {
          // Seconds with 6 decimals keep the microseconds exactly.
          char stamp[40];
          // The magnitude in unsigned arithmetic: negating INT64_MIN would overflow.
          const auto bits = static_cast<unsigned long long>(p.timestamp_us);
          const unsigned long long us = p.timestamp_us < 0 ? 0ULL - bits : bits;
          std::snprintf(stamp, sizeof stamp, "%s%llu.%06llu", p.timestamp_us < 0 ? "-" : "",
                        us / 1000000, us % 1000000);
          out << stamp;
          const Eigen::Quaterniond q(Eigen::Matrix3d(p.pose.topLeftCorner<3, 3>()));
          for (double v : {p.pose(0, 3), p.pose(1, 3), p.pose(2, 3), q.x(), q.y(), q.z(), q.w()}) {
            out << ' ';
            putNumber(out, v);
          }
          break;
        }
      }
      out << '\n';
    }
  });
}

Trajectory readTrajectory(const std::string& path, TrajectoryFormat format) {
  std::ifstream in = openInputFile(path, "trajectory file");
  Trajectory trajectory;
  std::string line;
  std::vector<double> values;
  std::string bad;
  int line_no = 0;
  const std::size_t expected = format == TrajectoryFormat::kKitti ? 12
                               : format == TrajectoryFormat::kTum ? 8
                                                                  : 13;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (format == TrajectoryFormat::kTum && line[line.find_first_not_of(" \t")] == '#') continue;
    const std::string where = path + ":" + std::to_string(line_no);
    if (!parseNumbers(line, values, bad))
      throw Error(where, "'" + bad + "' is not a finite number");
    if (values.size() != expected)
      throw Error(where, "expected " + std::to_string(expected) + " numbers, found " +
                             std::to_string(values.size()));
    std::string first;  // the stamp as written (KITTI lines have none)
    if (format != TrajectoryFormat::kKitti) std::istringstream(line) >> first;
    StampedPose p;
    switch (format) {
      case TrajectoryFormat::kKitti:
        p.pose = matrixFromTopRows(values.data());
        requireRigid(p.pose, where);
        break;
      case TrajectoryFormat::kBoreas: {
        p.timestamp_us = parseMicroseconds(first);
        if (p.timestamp_us < 0 || !isPlausibleTimestamp_us(p.timestamp_us))
          throw Error(where, "timestamp '" + first +
                                 "' is not an integer within [0, 2^53] us (the Boreas layout "
                                 "has no negative stamps)");
        p.pose = matrixFromTopRows(values.data() + 1);
        requireRigid(p.pose, where);
        p.pose = p.pose.inverse().eval();
        break;
      }
      case TrajectoryFormat::kTum: {
        if (!parseSecondsAsMicroseconds(first, values[0], p.timestamp_us))
          throw Error(where, "timestamp " + first +
                                 " s is outside +-2^53 us (about 285 years around 1970)");
        Eigen::Quaterniond q(values[7], values[4], values[5], values[6]);
        if (std::abs(q.norm() - 1.0) > 1e-3) throw Error(where, "quaternion is not unit length");
        p.pose.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix();
        p.pose.topRightCorner<3, 1>() << values[1], values[2], values[3];
        break;
      }
    }
    if (!(p.pose.topRightCorner<3, 1>().norm() <= kMaxPoseTranslation_m))
      throw Error(where, "the pose lies over 1e8 m from the origin");
    if (format != TrajectoryFormat::kKitti && !trajectory.empty() &&
        p.timestamp_us <= trajectory.back().timestamp_us)
      throw Error(where, "timestamp " + std::to_string(p.timestamp_us) +
                             " does not increase (previous " +
                             std::to_string(trajectory.back().timestamp_us) + ")");
    if (trajectory.size() >= kMaxTrajectoryPoses)
      throw Error(path, "holds over " + std::to_string(kMaxTrajectoryPoses) +
                            " poses, the limit of one trajectory (55 hours at 10 Hz)");
    trajectory.push_back(p);
  }
  return trajectory;
}

// A pose must be a rigid motion: the rotation block orthonormal with determinant +1. The
// tolerance admits files printed with 3 decimals (the authors' results: each entry off by up
// to 5e-4, so R^T R off by about 2e-3) and refuses anything that is not a rotation (an
// all-zero pose, a scaled or sheared matrix), which would otherwise give NaN or drift 0.
void requireRigid(const Eigen::Matrix4d& T, const std::string& where) {
  constexpr double kOrthonormalTolerance = 1e-2;
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(off <= kOrthonormalTolerance) || !(R.determinant() > 0))
    throw Error(where, "the rotation is not orthonormal (R^T R differs from I by " +
                           std::to_string(off) + ", determinant " +
                           std::to_string(R.determinant()) + ")");
  // A 4x4 from an array: its bottom row is part of every product the evaluation takes.
  if (!(T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).isZero(1e-9))
    throw Error(where, "the bottom row is not 0 0 0 1");
}

}  // namespace cfear
