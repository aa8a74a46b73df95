#include "cfear/study/cluster_submit.h"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "cfear/error.h"
#include "cfear/io/atomic_file.h"

extern char** environ;

namespace fs = std::filesystem;

namespace cfear::study {
namespace {

// A word for a POSIX shell script, quoted.
std::string quoted(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// 0,1,2,3,7,9,10 as 0-3,7,9-10 (tasks are in increasing order).
std::string ranges(const std::vector<std::size_t>& tasks) {
  std::string out;
  for (std::size_t i = 0; i < tasks.size();) {
    std::size_t j = i;
    while (j + 1 < tasks.size() && tasks[j + 1] == tasks[j] + 1) ++j;
    out += (out.empty() ? "" : ",") + std::to_string(tasks[i]) +
           (j > i ? "-" + std::to_string(tasks[j]) : "");
    i = j + 1;
  }
  return out;
}

}  // namespace

std::vector<std::size_t> pendingTasks(const StudyPlan& plan) {
  std::vector<std::size_t> out;
  for (std::size_t t = 0; t < plan.tasks.size(); ++t)
    for (std::size_t k : plan.tasks[t].settings)
      if (jobState(plan, plan.tasks[t].sequence, k) != JobState::kComplete) {
        out.push_back(t);
        break;
      }
  return out;
}

std::string slurmScript(const StudyPlan& plan, const std::string& binary,
                        const std::vector<std::size_t>& tasks, bool force) {
  const fs::path logs = plan.output / "slurm";
  // The #SBATCH lines are comments to the shell but options to sbatch, which reads them
  // unquoted: a newline would end the comment and make the rest a command; quotes,
  // backslashes and % mean something to sbatch. Refused, as are spaces (sbatch splits there).
  for (const unsigned char c : logs.string())
    if (c < 0x20 || c == 0x7f || c == ' ' || c == '%' || c == '"' || c == '\'' || c == '\\')
      throw Error(logs.string(),
                  "a Slurm output path may not hold a control character (a newline), a space, "
                  "a quote, a backslash or %");
  std::ostringstream s;
  s << "#!/bin/sh\n"
    << "# Written by cfear_study submit --slurm: one array task per study task; each runs the\n"
    << "# task's settings in lockstep. Resubmitting runs only what is not complete.\n"
    << "#SBATCH --job-name=cfear-" << plan.study.name << "\n"
    << "#SBATCH --array=" << ranges(tasks) << "\n"
    << "#SBATCH --output=" << (logs / "task-%a.out").string() << "\n"
    << "exec " << quoted(binary) << " run " << quoted(plan.study.file) << " --out "
    << quoted(plan.output.string()) << " --task \"$SLURM_ARRAY_TASK_ID\" --quiet"
    << (force ? " --force" : "") << "\n";
  return s.str();
}

int runProgram(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int failed = posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ);
  if (failed != 0)
    throw Error(argv[0], std::string("cannot start it: ") + std::strerror(failed) +
                             (failed == ENOENT ? " (is it installed and on PATH?)" : ""));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw Error(argv[0], std::string("waitpid: ") + std::strerror(errno));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int submitSlurm(const StudyPlan& plan, const std::string& binary,
                const std::vector<std::size_t>& tasks, bool force,
                const std::vector<std::string>& options) {
  const fs::path script = plan.output / "slurm" / "study.sbatch";
  fs::create_directories(script.parent_path());
  writeTextFileAtomically(script.string(),
                          [&](std::ostream& o) { o << slurmScript(plan, binary, tasks, force); });
  std::vector<std::string> argv{"sbatch"};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.push_back(script.string());
  return runProgram(argv);
}

int runGnuParallel(const StudyPlan& plan, const std::string& binary,
                   const std::vector<std::size_t>& tasks, int jobs, bool force,
                   const std::vector<std::string>& options) {
  std::vector<std::string> argv{"parallel", "--will-cite", "--jobs", std::to_string(jobs)};
  argv.insert(argv.end(), options.begin(), options.end());
  // parallel hands the command to a shell (also over ssh): quote each word.
  argv.insert(argv.end(), {quoted(binary), "run", quoted(plan.study.file), "--out",
                           quoted(plan.output.string()), "--task", "{}", "--quiet"});
  if (force) argv.push_back("--force");
  argv.push_back(":::");
  for (std::size_t t : tasks) argv.push_back(std::to_string(t));
  return runProgram(argv);
}

}  // namespace cfear::study
