#include "cfear/io/scan_report_csv.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>

#include "cfear/error.h"
#include "io/text_lines.h"
#include "text_fields.h"

namespace cfear {

namespace {

const char* const kColumns[] = {"timestamp_us",
                                "x_m",
                                "y_m",
                                "yaw_rad",
                                "points",
                                "features",
                                "filter_ms",
                                "compensation_ms",
                                "features_ms",
                                "registration_ms",
                                "keyframe_ms",
                                "process_ms",
                                "decode_ms",
                                "outer_iterations",
                                "inner_iterations",
                                "correspondences",
                                "stop_reason",
                                "fallback",
                                "keyframe",
                                "confidence"};

}  // namespace

std::string scanReportCsvRow(const ScanReport& r) {
  const char* format =
      "%lld,%.6f,%.6f,%.8f,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%d,%d,%s,%d,%d,%.3f\n";
  const auto print = [&](char* buffer, std::size_t size) {
    return std::snprintf(buffer, size, format, static_cast<long long>(r.timestamp_us), r.pose.x_m,
                         r.pose.y_m, r.pose.yaw_rad, r.points, r.features, r.filter_ms,
                         r.compensation_ms, r.features_ms, r.registration_ms, r.keyframe_ms,
                         r.process_ms, r.decode_ms, r.outer_iterations, r.inner_iterations,
                         r.correspondences, stopReasonName(r.reason).c_str(), r.fallback ? 1 : 0,
                         r.keyframe ? 1 : 0, r.confidence);
  };
  std::string row(static_cast<std::size_t>(print(nullptr, 0)) + 1, '\0');
  print(row.data(), row.size());
  row.pop_back();  // the terminating NUL
  return row;
}

ScanReportCsvWriter::ScanReportCsvWriter(const std::string& path) : path_(path), out_(path) {
  // The reason matters: "Too many open files" is a limit (ulimit -n), not a missing folder.
  if (!out_) throw Error(path, std::string("cannot create file (") + std::strerror(errno) + ")");
  for (std::size_t i = 0; i < std::size(kColumns); ++i) out_ << (i ? "," : "") << kColumns[i];
  out_ << '\n' << std::flush;
  if (!out_) throw Error(path_, "write failed (disk full?)");
}

void ScanReportCsvWriter::write(const ScanReport& report) {
  out_ << scanReportCsvRow(report) << std::flush;
  if (!out_) throw Error(path_, "write failed (disk full?)");
}

void ScanReportCsvWriter::commit() {
  out_.close();
  if (!out_) throw Error(path_, "write failed (disk full?)");
}

std::vector<ScanReport> readScanReports(const std::string& path) {
  const auto lines = detail::readLines(path, "per-scan CSV");
  if (lines.empty()) throw Error(path, "empty CSV file (expected a header line)");
  std::map<std::string, std::size_t> column;
  const auto header = detail::splitFields(lines[0], ',');
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  // Files written before keyframe_ms, process_ms, decode_ms and confidence existed are still
  // read (those times are then 0, the confidence 1).
  const auto optional = [](const std::string& name) {
    return name == "keyframe_ms" || name == "process_ms" || name == "decode_ms" ||
           name == "confidence";
  };
  for (const char* name : kColumns)
    if (!column.count(name) && !optional(name))
      detail::failAt(path, 0, std::string("no column '") + name + "'");
  std::vector<ScanReport> reports;
  for (std::size_t n = 1; n < lines.size(); ++n) {
    if (lines[n].empty()) continue;
    const auto f = detail::splitFields(lines[n], ',');
    if (f.size() != header.size())
      detail::failAt(path, n,
                     "expected " + std::to_string(header.size()) + " fields, found " +
                         std::to_string(f.size()));
    const auto number = [&](const char* name) {
      double v = 0;
      if (!detail::parseFiniteDouble(f[column[name]], v))
        detail::failAt(path, n, "'" + f[column[name]] + "' in column " + name + " is not a number");
      return v;
    };
    const auto count = [&](const char* name) {
      std::int64_t v = 0;
      if (!detail::parseInt64(f[column[name]], v) || v < 0 || v > INT32_MAX)
        detail::failAt(path, n,
                       "'" + f[column[name]] + "' in column " + name +
                           " is not a count (a whole number within 0..2^31-1)");
      return static_cast<int>(v);
    };
    ScanReport r;
    if (!detail::parseTimestamp_us(f[column["timestamp_us"]], r.timestamp_us))
      detail::failAt(path, n,
                     "'" + f[column["timestamp_us"]] +
                         "' in column timestamp_us is not a timestamp within +-2^53 us");
    r.pose = {number("x_m"), number("y_m"), number("yaw_rad")};
    r.points = count("points");
    r.features = count("features");
    // A stage's time: not negative, and under a day (1e300 ms was drawn in a timing figure).
    const auto milliseconds = [&](const char* name) {
      const double v = column.count(name) ? number(name) : 0.0;
      if (!(v >= 0 && v <= 86400e3))
        detail::failAt(
            path, n,
            "'" + f[column[name]] + "' in column " + name + " is not a time of 0 to 1 day");
      return v;
    };
    r.filter_ms = milliseconds("filter_ms");
    r.compensation_ms = milliseconds("compensation_ms");
    r.features_ms = milliseconds("features_ms");
    r.registration_ms = milliseconds("registration_ms");
    r.keyframe_ms = milliseconds("keyframe_ms");  // the last three: older files lack them
    r.process_ms = milliseconds("process_ms");
    r.decode_ms = milliseconds("decode_ms");
    r.outer_iterations = count("outer_iterations");
    r.inner_iterations = count("inner_iterations");
    r.correspondences = count("correspondences");
    try {
      r.reason = stopReasonFromName(f[column["stop_reason"]]);
    } catch (const Error& e) {
      detail::failAt(path, n, e.what());
    }
    r.fallback = count("fallback") != 0;
    r.keyframe = count("keyframe") != 0;
    if (column.count("confidence")) {
      r.confidence = number("confidence");
      if (!(r.confidence >= 0 && r.confidence <= 1))
        detail::failAt(path, n, "confidence " + f[column["confidence"]] + " is outside [0, 1]");
    }
    reports.push_back(r);
  }
  return reports;
}

}  // namespace cfear
