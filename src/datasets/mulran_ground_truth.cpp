#include <algorithm>
#include <cmath>

#include "cfear/angles.h"
#include "cfear/datasets/ground_truth.h"
#include "cfear/error.h"
#include "io/text_lines.h"
#include "text_fields.h"

namespace cfear {

using detail::failAt;

std::vector<MulranPoseRow> readMulranGlobalPose(const std::string& csv_path) {
  const auto lines = detail::readLines(csv_path, "MulRan global pose file");
  std::vector<MulranPoseRow> rows;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const auto f = detail::splitFields(lines[i], ',');
    MulranPoseRow r;
    if (f.size() != 13 || !detail::parseTimestamp_ns(f[0], r.t_ns)) {
      if (i == 0 && rows.empty()) continue;  // tolerate a header line
      failAt(csv_path, i, "expected t_ns (an integer within +-2^62 ns) and 12 pose values");
    }
    for (int k = 0; k < 12; ++k) {
      double v = 0;
      if (!detail::parseFiniteDouble(f[1 + k], v))
        failAt(csv_path, i, "pose value is not a finite number");
      r.pose(k / 4, k % 4) = v;
    }
    if (!rows.empty() && r.t_ns <= rows.back().t_ns)
      failAt(csv_path, i, "timestamp " + std::to_string(r.t_ns) + " does not increase");
    rows.push_back(r);
  }
  if (rows.empty()) throw Error(csv_path, "no poses in file");
  return rows;
}

Trajectory mulranPlanarTrajectory(const std::vector<MulranPoseRow>& rows,
                                  const std::vector<std::int64_t>& scan_times_ns,
                                  const std::string& csv_path) {
  Trajectory poses;
  for (std::int64_t t : scan_times_ns) {
    const auto hi =
        std::lower_bound(rows.begin(), rows.end(), t,
                         [](const MulranPoseRow& r, std::int64_t v) { return r.t_ns < v; });
    if (hi == rows.end() || (hi == rows.begin() && hi->t_ns != t))
      throw Error(csv_path,
                  "scan time " + std::to_string(t) + " ns is outside the pose file's span");
    if (hi->t_ns == t) {  // a pose exactly at the scan time is taken as it is
      const Se2 q = Se2::fromMatrix(hi->pose);
      poses.push_back({t / 1000, Se2{q.x_m, q.y_m, q.yaw_rad}.matrix()});
      continue;
    }
    const MulranPoseRow& b = *hi;
    const MulranPoseRow& a = hi == rows.begin() ? *hi : *(hi - 1);
    const double s = b.t_ns == a.t_ns ? 0.0 : static_cast<double>(t - a.t_ns) / (b.t_ns - a.t_ns);
    const Se2 pa = Se2::fromMatrix(a.pose), pb = Se2::fromMatrix(b.pose);
    const double dyaw = std::remainder(pb.yaw_rad - pa.yaw_rad, kTwoPi);
    poses.push_back({t / 1000, Se2{pa.x_m + s * (pb.x_m - pa.x_m), pa.y_m + s * (pb.y_m - pa.y_m),
                                   pa.yaw_rad + s * dyaw}
                                   .matrix()});
  }
  return relativeToFirst(poses);
}

}  // namespace cfear
