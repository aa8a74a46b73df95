#pragma once
// A dataset sequence read lazily: opening lists the scans and loads the ground truth;
// read(i) decodes one scan. The dataset kind is detected from the folder layout:
//   Oxford : radar/ + radar.timestamps            (ground truth: gt/radar_odometry.csv)
//   Boreas : radar/ + applanix/                    (ground truth: applanix/radar_poses.csv)
//   MulRan : sensor_data/radar/polar/ or a folder of <ns>.csv ray files
//            (ground truth: global_pose.csv at the sequence root)
//   RADIATE: Navtech_Polar/ + Navtech_Polar.txt   (no ground truth is read)
//   Bag    : a ROS 1 .bag or ROS 2 .db3 file, or a ROS 2 bag folder (bag_sequence.h; opened
//            with the default topics of BagOptions)
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cfear/dataset_kind.h"
#include "cfear/polar_scan.h"
#include "cfear/pose.h"

namespace cfear {

// Throws cfear::Error naming the folder if it matches no known layout (a bag, isBagPath, is
// kBag).
DatasetKind detectDatasetKind(const std::string& folder);
// The name a sequence folder is known by: its last meaningful component ("a/b/", "a/b/." and
// "a/b" give "b"; "sequence" if there is none).
std::string sequenceName(const std::string& folder);

struct ScanEntry {
  std::string path;                // the scan file
  std::string name;                // file stem: the dataset's own stamp for the scan
  std::int64_t name_stamp_us = 0;  // that stamp in microseconds
};

struct SequenceOptions {
  bool load_ground_truth = true;  // false: ignore ground-truth files even if present
  double range_resolution_m = 0;  // > 0 overrides the dataset's value
};

class ScanSequence {
 public:
  virtual ~ScanSequence() = default;
  DatasetKind kind() const { return kind_; }
  const std::string& folder() const { return folder_; }
  std::size_t size() const { return entries_.size(); }
  const ScanEntry& entry(std::size_t i) const { return entries_.at(i); }
  // Decodes scan i; throws cfear::Error naming the file on bad data.
  virtual PolarScan read(std::size_t i) const = 0;
  // One pose per scan (T_first_scan), if the sequence has ground truth.
  const std::optional<Trajectory>& groundTruth() const { return ground_truth_; }
  // Where the ground truth came from (empty if none).
  const std::string& groundTruthPath() const { return ground_truth_path_; }

 protected:
  ScanSequence(DatasetKind kind, std::string folder) : kind_(kind), folder_(std::move(folder)) {}
  DatasetKind kind_;
  std::string folder_;
  std::vector<ScanEntry> entries_;
  std::optional<Trajectory> ground_truth_;
  std::string ground_truth_path_;
};

std::unique_ptr<ScanSequence> openScanSequence(const std::string& folder,
                                               DatasetKind kind = DatasetKind::kAuto,
                                               const SequenceOptions& options = {});

std::unique_ptr<ScanSequence> openOxfordSequence(const std::string& folder,
                                                 const SequenceOptions& options);
std::unique_ptr<ScanSequence> openBoreasSequence(const std::string& folder,
                                                 const SequenceOptions& options);
std::unique_ptr<ScanSequence> openMulranSequence(const std::string& folder,
                                                 const SequenceOptions& options);
std::unique_ptr<ScanSequence> openRadiateSequence(const std::string& folder,
                                                  const SequenceOptions& options);

}  // namespace cfear
