#pragma once
// scans.csv, the per-scan record of an odometry run: a header line naming the columns, then
// one row per scan
//   timestamp_us, x_m, y_m, yaw_rad, points, features, filter_ms, compensation_ms,
//   features_ms, registration_ms, keyframe_ms, process_ms, decode_ms, outer_iterations,
//   inner_iterations, correspondences, stop_reason, fallback, keyframe, confidence
// (the times as ScanReport defines them, so that every figure of the run's timing can be
// recomputed from the file; files without the three newer time columns or the confidence
// are still read)
// The writer writes the file in place, inside a staged results folder (staged_folder.h: the
// folder, not the file, appears when complete), and flushes and checks every row, so a long
// run can be followed with tail -f and a full disk stops the run at the row it hit. The reader
// reads what the writer writes, by column name, and names the file and line of anything it
// cannot read.
#include <fstream>
#include <string>
#include <vector>

#include "cfear/odometry/scan_report.h"

namespace cfear {

class ScanReportCsvWriter {
 public:
  // Throws cfear::Error naming the file if it cannot be created.
  explicit ScanReportCsvWriter(const std::string& path);
  void write(const ScanReport& report);
  // Closes the file; throws cfear::Error if anything could not be written.
  void commit();

 private:
  std::string path_;
  std::ofstream out_;
};

// The row as the writer formats it (poses to the micrometre, times to 0.1 us).
std::string scanReportCsvRow(const ScanReport& report);

std::vector<ScanReport> readScanReports(const std::string& path);

}  // namespace cfear
