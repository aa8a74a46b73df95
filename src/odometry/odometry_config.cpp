#include "cfear/odometry/odometry_config.h"

#include "cfear/error.h"

namespace cfear {

std::vector<std::string> presetNames() {
  return {"cfear-1", "cfear-2", "cfear-3", "cfear-3-p2d", "cfear-ctf", "cfear-ctf-s10"};
}

// Only MulRan and Boreas differ from Oxford; RADIATE's CTS350-X is Oxford's sensor (the
// header says why no RADIATE value differs, and the reader test runs this on real scans).
OdometryConfig presetConfig(const std::string& name, DatasetKind dataset) {
  OdometryConfig c;
  c.preset = name;
  RegistrationParams& r = c.registration;
  r.loss = LossType::kHuber;
  r.loss_scale = 0.1;
  if (name == "cfear-1" || name == "cfear-2") {
    c.filter.k = 12;
    c.filter.z_min = dataset == DatasetKind::kMulran ? 70 : 60;
    c.features.grid_resolution_m = 3.5;
    c.features.intensity_weighting = false;
    c.max_keyframes = name == "cfear-1" ? 1 : 3;
    r.cost = CostType::kP2L;
    r.regularization = 1.0;
  } else if (name == "cfear-3") {
    c.filter.k = 40;
    c.filter.z_min = 60;
    c.features.grid_resolution_m = 3.0;
    c.max_keyframes = 4;
    r.cost = CostType::kP2P;
    r.regularization = 1.0;
  } else if (name == "cfear-3-p2d" || name == "cfear-ctf" || name == "cfear-ctf-s10") {
    c.filter.k = 12;
    c.filter.z_min = 60;
    c.features.grid_resolution_m = 3.0;
    c.max_keyframes = name == "cfear-ctf-s10" ? 10 : 4;
    r.cost = CostType::kP2D;
    r.coarse_to_fine = name != "cfear-3-p2d";
    r.regularization = dataset == DatasetKind::kBoreas ? 1.0 : 0.1;
  } else {
    throw Error(
        "", "unknown preset '" + name +
                "' (expected cfear-1, cfear-2, cfear-3, cfear-3-p2d, cfear-ctf or cfear-ctf-s10)");
  }
  return c;
}

}  // namespace cfear
