#include "cfear/datasets/scan_sequence.h"

#include <algorithm>
#include <filesystem>

#include "cfear/datasets/bag_sequence.h"
#include "cfear/error.h"
#include "cfear/timestamp.h"
#include "datasets/sequence_detail.h"
#include "text_fields.h"

namespace fs = std::filesystem;

namespace cfear {

std::string sequenceName(const std::string& folder) {
  fs::path p = fs::absolute(fs::path(folder)).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // "a/b/" and "a/b/." normalise to "a/b/"
  const std::string name = p.filename().string();
  return name.empty() ? "sequence" : name;
}

namespace detail {

bool isDirectory(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

bool isFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) return false;
  // A folder where a dataset has a file (gt/radar_odometry.csv) is a broken dataset, not a
  // missing file: said, instead of opening without ground truth.
  if (!fs::is_regular_file(status)) throw Error(path, "is a folder or device, not a file");
  return true;
}

std::vector<ScanEntry> listStampedFiles(const std::string& folder, const std::string& extension,
                                        std::int64_t stamp_units_per_us) {
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec) throw Error(folder, "cannot read folder (" + ec.message() + ")");
  std::vector<std::pair<std::int64_t, ScanEntry>> found;
  for (const auto& item : it) {
    if (item.path().extension() != extension) continue;
    const std::string stem = item.path().stem().string();
    std::int64_t stamp = 0;
    if (stem.empty() || !std::all_of(stem.begin(), stem.end(), ::isdigit) ||
        !parseInt64(stem, stamp))
      continue;
    if (stamp_units_per_us == 1000 ? !isPlausibleTimestamp_ns(stamp)
                                   : !isPlausibleTimestamp_us(stamp / stamp_units_per_us))
      throw Error(item.path().string(),
                  "the file name's timestamp is outside the readable range "
                  "(about 146 years around 1970)");
    found.push_back({stamp, {item.path().string(), stem, stamp / stamp_units_per_us}});
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  // "0<stamp>.png" beside "<stamp>.png" names the same time twice.
  for (std::size_t i = 1; i < found.size(); ++i)
    if (found[i].first == found[i - 1].first)
      throw Error(found[i].second.path, "names the same timestamp as " + found[i - 1].second.path);
  std::vector<ScanEntry> entries;
  for (auto& f : found) entries.push_back(std::move(f.second));
  return entries;
}

}  // namespace detail

DatasetKind detectDatasetKind(const std::string& folder) {
  using detail::isDirectory;
  using detail::isFile;
  if (isBagPath(folder)) return DatasetKind::kBag;
  if (!isDirectory(folder)) throw Error(folder, "not a folder (or it does not exist)");
  if (isDirectory(folder + "/radar") && isFile(folder + "/radar.timestamps"))
    return DatasetKind::kOxford;
  if (isDirectory(folder + "/radar") && isDirectory(folder + "/applanix"))
    return DatasetKind::kBoreas;
  if (isDirectory(folder + "/Navtech_Polar") && isFile(folder + "/Navtech_Polar.txt"))
    return DatasetKind::kRadiate;
  if (isDirectory(folder + "/sensor_data/radar/polar")) return DatasetKind::kMulran;
  if (!detail::listStampedFiles(folder, ".csv", 1000).empty()) return DatasetKind::kMulran;
  if (isDirectory(folder + "/radar")) return DatasetKind::kBoreas;  // Boreas without ground truth
  throw Error(folder,
              "not a radar dataset folder (expected Oxford radar/ + radar.timestamps, Boreas "
              "radar/ + applanix/, MulRan sensor_data/radar/polar/, or RADIATE Navtech_Polar/ + "
              "Navtech_Polar.txt)");
}

std::unique_ptr<ScanSequence> openScanSequence(const std::string& folder, DatasetKind kind,
                                               const SequenceOptions& options) {
  if (folder.empty()) throw Error("", "no dataset folder given (an empty path)");
  // 0 keeps each dataset's own resolution; anything else must be one a scan can have.
  if (options.range_resolution_m != 0 && !(options.range_resolution_m >= kMinRangeResolution_m &&
                                           options.range_resolution_m <= kMaxRangeResolution_m))
    throw Error(folder, "range resolution " + std::to_string(options.range_resolution_m) +
                            " m is not within [0.001, 100] m (0: the dataset's own)");
  if (kind == DatasetKind::kAuto) kind = detectDatasetKind(folder);
  std::unique_ptr<ScanSequence> sequence;
  switch (kind) {
    case DatasetKind::kOxford:
      sequence = openOxfordSequence(folder, options);
      break;
    case DatasetKind::kBoreas:
      sequence = openBoreasSequence(folder, options);
      break;
    case DatasetKind::kMulran:
      sequence = openMulranSequence(folder, options);
      break;
    case DatasetKind::kRadiate:
      sequence = openRadiateSequence(folder, options);
      break;
    case DatasetKind::kBag: {
      BagOptions bag;
      bag.load_ground_truth = options.load_ground_truth;
      bag.range_resolution_m = options.range_resolution_m;
      sequence = openBag(folder, bag);
      break;
    }
    case DatasetKind::kAuto:
      break;
  }
  if (!sequence || sequence->size() == 0)
    throw Error(folder, "no radar scans found in the " + datasetKindName(kind) + " layout");
  return sequence;
}

}  // namespace cfear
