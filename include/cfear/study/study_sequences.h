#pragma once
// The sequences a study names, found in the dataset roots in their own layouts, each with the
// stable label its job folders are filed under.
#include <string>
#include <vector>

#include "cfear/run/input_spec.h"
#include "cfear/study/study_file.h"

namespace cfear::study {

struct StudySequence {
  std::string dataset;  // the group's dataset ("boreas", "sim", ...): the report's tables
  std::string label;    // inputLabel: the sequence folder's name, sim_urban_1500m, ...
  InputSpec input;
};

// The seed paper's training sequences of a dataset, as its published runs list them
// (docs/datasets.md, "Published splits"); empty for a dataset without one.
const std::vector<std::string>& trainingSequences(const std::string& dataset);

// Every group's sequences in the study file's order; within a root, sorted by name. Throws
// cfear::Error naming the entry for a root that does not exist or holds no sequence of the
// dataset, a name that matches nothing, or two sequences with the same label.
std::vector<StudySequence> selectSequences(const StudyDefinition& study);

}  // namespace cfear::study
