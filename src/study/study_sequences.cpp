#include "cfear/study/study_sequences.h"

#include <fnmatch.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "cfear/datasets/bag_sequence.h"
#include "cfear/error.h"

namespace fs = std::filesystem;

namespace cfear::study {

const std::vector<std::string>& trainingSequences(const std::string& dataset) {
  // The sequences of every CFEAR-3-P2D training run the seed's authors published
  // (../shared/data/cfear_2024_all_p2d/*_eval.csv, column "sequence"); docs/datasets.md.
  static const std::map<std::string, std::vector<std::string>> splits = {
      {"boreas", {"boreas-2020-11-26-13-58", "boreas-2020-12-01-13-26", "boreas-2020-12-18-13-44",
                  "boreas-2021-01-15-12-17", "boreas-2021-01-19-15-08", "boreas-2021-01-26-11-22",
                  "boreas-2021-02-02-14-07", "boreas-2021-03-02-13-38", "boreas-2021-03-23-12-43",
                  "boreas-2021-03-30-14-23", "boreas-2021-04-08-12-44", "boreas-2021-04-13-14-49",
                  "boreas-2021-04-15-18-55", "boreas-2021-04-20-14-11", "boreas-2021-04-29-15-55",
                  "boreas-2021-05-06-13-19", "boreas-2021-05-13-16-11", "boreas-2021-06-03-16-00",
                  "boreas-2021-06-17-17-52", "boreas-2021-08-05-13-34", "boreas-2021-09-02-11-42",
                  "boreas-2021-09-07-09-35", "boreas-2021-10-15-12-35"}},
      {"mulran",
       {"DCC01", "DCC02", "DCC03", "KAIST01", "KAIST02", "KAIST03", "Riverside01", "Riverside02"}},
      {"oxford",
       {"2019-01-10-11-46-21-radar-oxford-10k", "2019-01-10-12-32-52-radar-oxford-10k",
        "2019-01-16-11-53-11-radar-oxford-10k", "2019-01-16-13-09-37-radar-oxford-10k",
        "2019-01-17-13-26-39-radar-oxford-10k", "2019-01-18-14-14-42-radar-oxford-10k",
        "2019-01-18-14-46-59-radar-oxford-10k", "2019-01-18-15-20-12-radar-oxford-10k"}}};
  static const std::vector<std::string> none;
  const auto it = splits.find(dataset);
  return it == splits.end() ? none : it->second;
}

namespace {

bool isKind(const fs::path& folder, DatasetKind kind) {
  try {
    return detectDatasetKind(folder.string()) == kind;
  } catch (const Error&) {
    return false;
  }
}

// The sequence folders of a group: the root itself if it is one, else its subfolders that
// are, filtered by `take`. For `dataset: bag` the sequences are bags: .bag and .db3 files and
// ROS 2 bag folders (the root may be one bag).
std::vector<std::string> folders(const SequenceGroup& g, DatasetKind kind) {
  std::error_code ec;
  const bool bags = kind == DatasetKind::kBag;
  if (!fs::is_directory(g.root, ec) && !(bags && isBagPath(g.root)))
    throw Error(g.where, g.root + (bags ? ": no such folder or bag" : ": no such folder"));
  if (isKind(g.root, kind)) {
    if (g.take != std::vector<std::string>{"all"})
      throw Error(g.where, g.root + " is one sequence; 'take' applies to a dataset root");
    return {g.root};
  }
  std::vector<fs::path> found;
  for (const auto& item : fs::directory_iterator(g.root, ec))
    if ((item.is_directory() || bags) && isKind(item.path(), kind)) found.push_back(item.path());
  std::sort(found.begin(), found.end());
  if (found.empty()) throw Error(g.where, g.root + " holds no " + g.dataset + " sequence folder");
  std::vector<std::string> patterns = g.take;
  if (patterns == std::vector<std::string>{"train"}) {
    patterns = trainingSequences(g.dataset);
    if (patterns.empty()) throw Error(g.where, "no published training split for " + g.dataset);
  }
  std::vector<std::string> out;
  for (const auto& pattern : patterns) {
    std::size_t matched = 0;
    for (const auto& f : found)
      if (pattern == "all" || fnmatch(pattern.c_str(), f.filename().c_str(), 0) == 0 ||
          (bags && fnmatch(pattern.c_str(), f.stem().c_str(), 0) == 0)) {
        if (std::find(out.begin(), out.end(), f.string()) == out.end()) out.push_back(f.string());
        ++matched;
      }
    if (matched == 0)
      throw Error(g.where, "'" + pattern + "' matches no " + g.dataset + " sequence in " + g.root);
  }
  return out;
}

}  // namespace

std::vector<StudySequence> selectSequences(const StudyDefinition& study) {
  std::vector<StudySequence> out;
  for (const SequenceGroup& g : study.groups) {
    if (g.dataset == "sim") {
      for (const auto& spec : g.take) {
        if (spec.rfind("sim", 0) != 0)
          throw Error(g.where, "'" + spec +
                                   "' is not a simulated input (sim:SCENE[:M], "
                                   "sim-along:FILE)");
        for (std::uint32_t seed : g.seeds) {
          StudySequence s{"sim", "", parseInputSpec(spec, seed)};
          if (s.input.simulation) s.input.simulation->max_scans = study.max_scans;
          s.label = inputLabel(s.input);
          out.push_back(s);
        }
      }
      continue;
    }
    DatasetKind kind = DatasetKind::kAuto;
    try {
      kind = datasetKindFromName(g.dataset);
    } catch (const Error& e) {
      throw Error(g.where, e.what());
    }
    if (kind == DatasetKind::kAuto) throw Error(g.where, "name the dataset, not 'auto'");
    for (const auto& folder : folders(g, kind)) {
      StudySequence s{g.dataset, "", folderInput(folder, kind)};
      s.label = inputLabel(s.input);
      out.push_back(s);
    }
  }
  std::set<std::string> labels;
  for (const auto& s : out)
    if (!labels.insert(s.label).second)
      throw Error(study.file, "two sequences are both named '" + s.label +
                                  "'; their results would share a folder");
  return out;
}

}  // namespace cfear::study
