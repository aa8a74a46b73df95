#pragma once
// The results of a study's jobs, evaluated: read from the job folders of a study
// (jobs/<sequence>/<setting>/ with job.txt, trajectory_kitti.txt, ground_truth_kitti.txt,
// scans.csv), or from the seed authors' published runs (job_N/ with est/01.txt, gt/01.txt
// and pars.txt, as in ../shared/data/cfear_2024_all_p2d).
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cfear/eval/drift_metric.h"
#include "cfear/eval/trajectory_errors.h"
#include "cfear/study/study_plan.h"

namespace cfear::study {

struct JobResult {
  std::string dataset, sequence, setting, preset;
  std::vector<std::pair<std::string, std::string>> values;  // the setting's grid values
  std::string folder;                                       // the job folder
  std::size_t poses = 0;
  double path_m = 0;  // ground-truth path length
  bool has_ground_truth = false;
  DriftResult drift;                    // KITTI, every 10th frame, segments pooled (authors')
  std::optional<DriftResult> pyboreas;  // Boreas: pyboreas' 2-D protocol, every 4th frame
  TrajectoryErrors errors;
  double median_ms = -1;      // time per scan; < 0 when unknown
  std::string timing_source;  // "this machine" or "authors' machine (full-est avg)"
};

// The jobs of `plan` in plan order (sequences, then settings); a job that is not complete is
// named in `missing` instead. Throws cfear::Error naming the file that cannot be read.
std::vector<JobResult> readStudyResults(const StudyPlan& plan, std::vector<std::string>& missing);

// Every job folder under `folder` (ours: holding job.txt; the authors': job_N with
// pars.txt), searched three levels deep, sorted by path. Throws if there is none.
std::vector<JobResult> readResultsFolder(const std::string& folder,
                                         std::vector<std::string>& missing);

// One job folder of ours.
JobResult readJobFolder(const std::string& folder);
// One job of the authors (job_N with est/01.txt, gt/01.txt, pars.txt).
JobResult readPublishedJob(const std::string& folder);

}  // namespace cfear::study
