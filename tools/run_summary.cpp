#include "run_summary.h"

#include <sys/resource.h>

#include <cstdio>
#include <functional>

#include "cfear/eval/statistics.h"

namespace cfear::cli {

void printRunSummary(const std::string& name, const OdometryConfig& config, const LockstepRun& run,
                     std::size_t n, double wall_s, bool interrupted) {
  // Zero, not NaN, before the first scan.
  const auto column = [&](const std::function<double(const ScanReport&)>& time) {
    std::vector<double> v;
    for (const auto& r : run.reports) v.push_back(time(r));
    return v;
  };
  const auto row = [&](const char* stage, const std::vector<double>& v) {
    if (v.empty()) return std::printf("| %s | 0.000 | 0.000 |\n", stage);
    return std::printf("| %s | %.3f | %.3f |\n", stage, medianOf(v), percentileOf(v, 99));
  };
  const auto stage = [&](double ScanReport::*ms) {
    return column([ms](const ScanReport& r) { return r.*ms; });
  };
  std::size_t fallbacks = 0, degenerate = 0, keyframes = 0;
  for (const auto& r : run.reports) {
    fallbacks += r.fallback;
    degenerate += r.reason == StopReason::kDegenerate;
    keyframes += r.keyframe;
  }
  const auto total = column([](const ScanReport& r) { return r.totalMs(); });
  const double total_ms = total.empty() ? 0.0 : medianOf(total);
  std::printf("\ncfear_odometry: %s, %s, %zu of %zu scans%s\n", name.c_str(), config.preset.c_str(),
              run.reports.size(), n, interrupted ? " (interrupted)" : "");
  std::printf("| stage | median ms per scan | p99 ms |\n| --- | --- | --- |\n");
  row("decoding (reader threads)", stage(&ScanReport::decode_ms));
  row("k-strongest filter", stage(&ScanReport::filter_ms));
  row("motion compensation", stage(&ScanReport::compensation_ms));
  row("surface points", stage(&ScanReport::features_ms));
  row("registration", stage(&ScanReport::registration_ms));
  row("keyframe update", stage(&ScanReport::keyframe_ms));
  std::printf("| total (decoding excluded) | %.3f (%.0f Hz) | %.3f |\n", total_ms,
              total_ms > 0 ? 1000.0 / total_ms : 0.0,
              total.empty() ? 0.0 : percentileOf(total, 99));
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);  // ru_maxrss is in KiB on Linux
  std::printf(
      "keyframes %zu, fallbacks to the guess %zu (degenerate %zu), wall time %.1f s, peak memory "
      "%.0f MB\n",
      keyframes, fallbacks, degenerate, wall_s, usage.ru_maxrss / 1024.0);
  std::printf("confidence: %s\n", confidenceSummary(run.reports).c_str());
}

}  // namespace cfear::cli
