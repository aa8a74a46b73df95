#pragma once
// Running a study's tasks elsewhere: as a Slurm job array (one array task per study task,
// each running `cfear_study run STUDY --task I`) or through GNU parallel (local slots, or
// ssh hosts with --sshloginfile). Every task runs the same binary on the same study file and
// results folder, so those paths must be the same on every node (a shared file system). A job
// whose staging folder another host made is left alone (that run may still be going), unless
// --force; so resubmit only what has finished or failed.
#include <cstddef>
#include <string>
#include <vector>

#include "cfear/study/study_plan.h"

namespace cfear::study {

// The tasks with at least one job that is not complete.
std::vector<std::size_t> pendingTasks(const StudyPlan& plan);

// The sbatch script: #SBATCH lines (job name, the array of `tasks`, output files in
// <output>/slurm/), then the command; `binary` is cfear_study's absolute path.
// The array is written as ranges (0-9,12,20-31), as Slurm's --array takes it; its size is
// limited by the cluster's MaxArraySize (1001 by default). Throws cfear::Error for an output
// path that #SBATCH lines cannot hold (a space, or % which Slurm reads as a pattern).
std::string slurmScript(const StudyPlan& plan, const std::string& binary,
                        const std::vector<std::size_t>& tasks, bool force = false);

// Writes <output>/slurm/study.sbatch and runs `sbatch [options] <script>`; returns sbatch's
// exit status (with --wait among the options: non-zero when an array task failed). Throws
// cfear::Error if sbatch cannot be started.
int submitSlurm(const StudyPlan& plan, const std::string& binary,
                const std::vector<std::size_t>& tasks, bool force,
                const std::vector<std::string>& options);

// Runs `parallel --will-cite --jobs N [options] <binary> run <study> --out <out> --task {}
// ::: <tasks>`; returns parallel's exit status (the number of failed tasks, up to 101).
int runGnuParallel(const StudyPlan& plan, const std::string& binary,
                   const std::vector<std::size_t>& tasks, int jobs, bool force,
                   const std::vector<std::string>& options);

// Runs a program with arguments (no shell), its output passed through; returns its exit
// status, 128 + N when killed by signal N. Throws cfear::Error if it cannot be started.
int runProgram(const std::vector<std::string>& argv);

}  // namespace cfear::study
