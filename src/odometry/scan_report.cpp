#include "cfear/odometry/scan_report.h"

#include <cstdio>

namespace cfear {

std::vector<TimeSpan> lowConfidenceSpans(const std::vector<ScanReport>& reports) {
  std::vector<TimeSpan> spans;
  if (reports.empty()) return spans;
  const std::int64_t t0 = reports.front().timestamp_us;
  bool open = false;
  for (const ScanReport& r : reports) {
    const double t_s = 1e-6 * static_cast<double>(r.timestamp_us - t0);
    if (r.lowConfidence()) {
      if (!open) spans.push_back({t_s, t_s, 0});
      spans.back().to_s = t_s;
      ++spans.back().scans;
      open = true;
    } else {
      open = false;
    }
  }
  return spans;
}

std::string confidenceSummary(const std::vector<ScanReport>& reports, std::size_t max_spans) {
  const std::vector<TimeSpan> spans = lowConfidenceSpans(reports);
  std::size_t low = 0;
  for (const TimeSpan& s : spans) low += s.scans;
  std::string text =
      std::to_string(reports.size()) + " scans, " + std::to_string(low) + " of them low confidence";
  char buffer[64];
  for (std::size_t i = 0; i < spans.size() && i < max_spans; ++i) {
    if (spans[i].scans == 1)
      std::snprintf(buffer, sizeof buffer, "%s%.1f s", i ? ", " : ": ", spans[i].from_s);
    else
      std::snprintf(buffer, sizeof buffer, "%s%.1f-%.1f s", i ? ", " : ": ", spans[i].from_s,
                    spans[i].to_s);
    text += buffer;
  }
  if (spans.size() > max_spans)
    text += " and " + std::to_string(spans.size() - max_spans) + " more spans (scans.csv)";
  return text;
}

}  // namespace cfear
