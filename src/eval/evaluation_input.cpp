#include "cfear/eval/evaluation_input.h"

#include "cfear/error.h"
#include "cfear/io/trajectory_io.h"

namespace cfear {

void checkEvaluatedPoses(const Trajectory& trajectory, const std::string& what) {
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const Eigen::Matrix4d& T = trajectory[i].pose;
    const std::string where = what + " pose " + std::to_string(i);
    if (!T.allFinite()) throw Error(where, "holds a NaN or infinite entry");
    if (!(T.topRightCorner<3, 1>().norm() <= kMaxPoseTranslation_m))
      throw Error(where, "lies over 1e8 m from the origin");
    requireRigid(T, where);
  }
}

}  // namespace cfear
