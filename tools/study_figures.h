#pragma once
// cfear_study report's figures: drift against each swept parameter and, with timing,
// accuracy against time per scan for each dataset (docs/study.md). Without VTK in the build
// it says so in one line instead.
#include <filesystem>
#include <vector>

#include "cfear/study/study_results.h"

void drawStudyFigures(const std::vector<cfear::study::JobResult>& jobs, bool timing,
                      const std::filesystem::path& out);
