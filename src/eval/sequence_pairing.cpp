#include "cfear/eval/sequence_pairing.h"

#include <algorithm>
#include <cstdlib>

#include "cfear/error.h"

namespace cfear {

namespace {
// A file stamp written through a double can come back a microsecond off: the authors' Boreas
// prediction files (cfear_2024_workshop, est/boreas/*.txt) stamp scan 1630597331060160 as
// ...159. Scans are 250 ms apart, so 1 ms still names one scan and no other.
constexpr std::int64_t kFileStampTolerance_us = 1000;
}  // namespace

PairedTrajectories pairWithSequence(const SequenceGroundTruth& gt, const std::string& est_path,
                                    std::optional<TrajectoryFormat> format) {
  const TrajectoryFormat est_format = format ? *format : detectTrajectoryFormat(est_path);
  PairedTrajectories p{{}, readTrajectory(est_path, est_format)};
  switch (est_format) {
    case TrajectoryFormat::kBoreas: {
      const auto& stamps = gt.file_stamps_us;  // sorted: the readers list scans in time order
      for (std::size_t k = 0; k < p.estimate.size(); ++k) {
        const std::int64_t t = p.estimate[k].timestamp_us;
        const auto it = std::lower_bound(stamps.begin(), stamps.end(), t - kFileStampTolerance_us);
        if (it == stamps.end() || std::llabs(*it - t) > kFileStampTolerance_us)
          throw Error(est_path, "pose " + std::to_string(k + 1) + " is stamped " +
                                    std::to_string(t) + " us, which names no scan of " + gt.folder +
                                    " (Boreas-format stamps are the scans' file names)");
        p.ground_truth.push_back(gt.poses[static_cast<std::size_t>(it - stamps.begin())]);
      }
      break;
    }
    case TrajectoryFormat::kTum:
      p.ground_truth = gt.poses;
      pairByTimestamp(p.ground_truth, p.estimate, gt.source, est_path);
      break;
    case TrajectoryFormat::kKitti:
      if (p.estimate.size() != gt.poses.size())
        throw Error(est_path, std::to_string(p.estimate.size()) + " poses but " + gt.folder +
                                  " has " + std::to_string(gt.poses.size()) +
                                  " scans (a KITTI file has no stamps to pair fewer)");
      p.ground_truth = gt.poses;
      break;
  }
  return p;
}

}  // namespace cfear
