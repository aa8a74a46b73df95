#pragma once
// What a study will cost, from rates measured on this machine: each dataset's first sequence
// is decoded for a few scans and every preset, at its own values, runs over them. An estimate:
// the grid's values are not measured (more keyframes or points cost more), and the first scans
// of a run have fewer keyframes, so the odometry rate is a lower bound; decoding is close.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "cfear/study/study_plan.h"

namespace cfear::study {

struct DatasetRates {
  double read_ms = 0;                       // median decode (render) time per scan
  std::map<std::string, double> preset_ms;  // median odometry time per scan, per preset
};

struct CostEstimate {
  std::vector<std::size_t> scans;             // per sequence (after max_scans)
  std::map<std::string, DatasetRates> rates;  // per dataset name of the study
  std::size_t jobs_pending = 0, jobs_complete = 0, tasks_pending = 0;
  double cpu_seconds_pending = 0;           // decoding once per task + every job's odometry
  double cpu_seconds_without_lockstep = 0;  // the same with one decode per job
  std::size_t measured_scans = 0;
};

CostEstimate estimateCost(const StudyPlan& plan, std::size_t measure_scans = 30);

}  // namespace cfear::study
