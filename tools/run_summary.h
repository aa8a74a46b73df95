#pragma once
// cfear_odometry's closing summary: the median and p99 time of each stage per scan, keyframes,
// fallbacks, wall time, peak memory and the confidence spans.
#include <cstddef>
#include <string>

#include "cfear/odometry/odometry_config.h"
#include "cfear/run/lockstep.h"

namespace cfear::cli {

void printRunSummary(const std::string& name, const OdometryConfig& config, const LockstepRun& run,
                     std::size_t n, double wall_s, bool interrupted);

}  // namespace cfear::cli
