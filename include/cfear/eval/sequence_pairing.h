#pragma once
// An estimate paired with a dataset sequence's ground truth scan by scan, so that a run that
// covered only some scans (--max-scans, or stopped by a signal) pairs with exactly those:
//   Boreas format (<sequence>.txt, pyboreas predictions): each line's stamp is a scan's file
//     name and must name a scan of the sequence (within 1 ms: writers that go through a
//     double lose a microsecond);
//   TUM: by time, nearest within a tenth of a frame interval (as readPairedTrajectories);
//   KITTI: no stamps, so line i is scan i and the file must have one line per scan.
#include <optional>
#include <string>

#include "cfear/eval/sequence_ground_truth.h"
#include "cfear/eval/trajectory_pairing.h"

namespace cfear {

// Throws cfear::Error naming the estimate file for a pose without a scan, or a KITTI file
// whose length is not the sequence's.
PairedTrajectories pairWithSequence(const SequenceGroundTruth& ground_truth,
                                    const std::string& estimate_path,
                                    std::optional<TrajectoryFormat> format = {});

}  // namespace cfear
