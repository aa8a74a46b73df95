#pragma once
// A study file: which sequences, which presets and which parameter grid, as YAML. Every
// setting of the grid runs on every sequence; the results of each (sequence, setting) pair go
// to one job folder. Example (docs/study.md has the whole reference):
//
//   study: keyframes-and-cost
//   output: results/keyframes-and-cost   # relative to this file; default results/<study>
//   max_scans: 800                       # optional: each sequence's first N scans
//   sequences:
//     - dataset: boreas                  # oxford, boreas, mulran, radiate or sim
//       root: /data/boreas               # a dataset root of sequence folders, or one sequence
//       take: train                      # all, train (the seed's training set) or a list of
//                                        # names and glob patterns
//     - dataset: sim
//       take: [sim:urban:1500, "sim-along:../shared/data/boreas_gt/x.csv"]
//       seeds: [7, 8]
//   presets: [cfear-3-p2d, cfear-3]
//   grid:                                # configuration keys (config.txt's names)
//     max_keyframes: [1, 4, 10]
//     k: {from: 8, to: 16, step: 4}
//
// Relative paths are taken from the study file's folder, so a study file can travel with the
// data it names.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cfear::study {

struct SequenceGroup {
  std::string dataset;               // "oxford", "boreas", "mulran", "radiate" or "sim"
  std::string root;                  // real datasets: a root or one sequence folder
  std::vector<std::string> take;     // "all", "train", names, patterns; sim: input specs
  std::vector<std::uint32_t> seeds;  // sim only; default {7}
  std::string where;                 // "<file>:<line>" of the entry, for messages
};

struct GridAxis {
  std::string key;                  // a configuration key
  std::vector<std::string> values;  // as text, exactly as config.txt would hold them
  std::string where;
};

struct StudyDefinition {
  std::string name;
  std::string file;    // the study file itself (absolute)
  std::string output;  // results folder (absolute)
  std::size_t max_scans = 0;
  std::size_t settings_per_task = 0;  // 0: every setting of a sequence in one task
  std::vector<SequenceGroup> groups;
  std::vector<std::string> presets;
  std::vector<GridAxis> grid;
};

// Throws cfear::Error naming the file and line of anything it cannot use: an unknown key, a
// missing required one, a value of the wrong type, an empty list, a range that does not
// step up to its end.
StudyDefinition readStudyFile(const std::string& path);
StudyDefinition parseStudyText(const std::string& yaml, const std::string& path);

}  // namespace cfear::study
