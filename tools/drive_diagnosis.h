#pragma once
// The engine of cfear_diagnose: CFEAR on a simulated drive whose scene can be taken apart,
// with what the simulator knows and a dataset does not: which returns are moving traffic,
// which pairs of consecutive poses went wrong, and whether the per-scan confidence said so.
#include <functional>
#include <string>
#include <vector>

#include "cfear/eval/pair_accuracy.h"
#include "cfear/odometry/odometry_config.h"
#include "cfear/sim/simulated_sequence.h"

namespace cfear::diagnose {

struct Options {
  sim::SimulationParams sim;
  OdometryConfig config;
  std::vector<std::size_t> figure_scans;  // scans to draw (match_figure.h)
  std::string figure_folder;              // where; empty: no figures
};

struct Result {
  std::size_t scans = 0;
  Accuracy accuracy;
  std::size_t gross_after_20 = 0;  // gross pairs from scan 20 on (the start settles first)
  std::size_t fallbacks = 0, degenerate = 0, weak = 0, slid = 0;
  FlagDetection confidence;    // low-confidence scans against the gross pairs, from scan 1
  double traffic_points = 0;   // share of the k-strongest points that lie on moving vehicles
  double traffic_matches = 0;  // share of the registrations' pairs whose scan surface point does
  double path_ratio = 0;       // estimated path length / true path length
  std::vector<std::string> figures;  // written
};

// `progress(i, n)` after each scan. Throws cfear::Error as the odometry and simulator do.
Result run(const Options& options, const std::function<void(std::size_t, std::size_t)>& progress);

}  // namespace cfear::diagnose
