#include "cfear/study/study_plan.h"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "cfear/error.h"
#include "cfear/io/input_file.h"
#include "cfear/io/run_files.h"
#include "cfear/odometry/config_text.h"

namespace fs = std::filesystem;

namespace cfear::study {
namespace {

DatasetKind kindOf(const StudySequence& s) {
  return s.input.simulation ? DatasetKind::kOxford : s.input.dataset;  // the sim is a CTS350-X
}

std::string fileText(const fs::path& path) {  // "" when missing: the job is not complete
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return "";
  std::ifstream in = openInputFile(path.string(), "job file", kMaxSettingsFileBytes);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

fs::path StudyPlan::jobFolder(std::size_t sequence, std::size_t setting) const {
  return output / "jobs" / sequences.at(sequence).label / settings.at(setting).name();
}

StudyPlan planStudy(const StudyDefinition& study, const std::string& output) {
  StudyPlan plan;
  plan.study = study;
  plan.output = fs::absolute(output.empty() ? study.output : output).lexically_normal();
  for (const GridAxis& axis : study.grid)
    for (const auto& value : axis.values)
      if (value.find_first_of("+/\\ \t") != std::string::npos)
        throw Error(axis.where, "'" + axis.key + "' value '" + value +
                                    "' holds a character a folder name cannot (+, /, space)");
  plan.settings = expandSettings(study);
  std::set<std::string> names;
  for (const Setting& s : plan.settings)
    if (s.name().size() > 255)  // NAME_MAX: the job folder could not be made
      throw Error(study.file, "the setting " + s.name().substr(0, 60) +
                                  "... makes a folder name over 255 characters; sweep fewer keys");
  for (const Setting& s : plan.settings)
    if (!names.insert(s.name()).second)
      throw Error(study.file,
                  "the setting " + s.name() + " appears twice (a preset listed twice?)");
  plan.sequences = selectSequences(study);
  std::set<DatasetKind> kinds;
  for (const auto& s : plan.sequences) kinds.insert(kindOf(s));
  for (DatasetKind kind : kinds) {
    std::map<std::string, std::string> made_by;  // configuration text -> the setting
    for (const Setting& s : plan.settings) {
      std::string text;
      try {
        text = configToText(settingConfig(s, kind));
      } catch (const Error& e) {
        throw Error(study.file, "setting " + s.name() + ": " + e.what());
      }
      // "1" and "1.0", or a key and its deprecated name, would run one job twice.
      const auto [it, fresh] = made_by.emplace(text, s.name());
      if (!fresh)
        throw Error(study.file,
                    "settings " + it->second + " and " + s.name() + " are the same configuration");
    }
  }
  const std::size_t per_task =
      study.settings_per_task == 0 ? plan.settings.size() : study.settings_per_task;
  for (std::size_t q = 0; q < plan.sequences.size(); ++q)
    for (std::size_t first = 0; first < plan.settings.size(); first += per_task) {
      StudyTask task{q, {}};
      for (std::size_t k = first; k < std::min(first + per_task, plan.settings.size()); ++k)
        task.settings.push_back(k);
      plan.tasks.push_back(task);
    }
  return plan;
}

std::string jobConfigText(const StudyPlan& plan, std::size_t sequence, std::size_t setting) {
  return configToText(
      settingConfig(plan.settings.at(setting), kindOf(plan.sequences.at(sequence))));
}

JobState jobState(const StudyPlan& plan, std::size_t sequence, std::size_t setting) {
  const fs::path folder = plan.jobFolder(sequence, setting);
  std::error_code ec;
  if (!fs::exists(folder / run_files::kStatus, ec)) {
    bool any = false;
    if (fs::is_directory(folder, ec))
      for (const auto& item : fs::directory_iterator(folder, ec))
        any =
            any || item.path().filename().string().rfind("." + folder.filename().string(), 0) != 0;
    return any ? JobState::kPartial : JobState::kPending;
  }
  const std::string status = fileText(folder / run_files::kStatus);
  if (status.rfind("status complete\n", 0) != 0) return JobState::kPartial;
  std::istringstream lines(fileText(folder / run_files::kConfig));
  std::string config;  // config.txt without its comment lines
  for (std::string line; std::getline(lines, line);)
    if (line.rfind('#', 0) != 0) config += line + "\n";
  return config == jobConfigText(plan, sequence, setting) ? JobState::kComplete
                                                          : JobState::kConflict;
}

std::string jobDescription(const StudyPlan& plan, std::size_t sequence, std::size_t setting) {
  const StudySequence& q = plan.sequences.at(sequence);
  const Setting& s = plan.settings.at(setting);
  std::string text = "study " + plan.study.name + "\ndataset " + q.dataset + "\nsequence " +
                     q.label + "\nsetting " + s.name() + "\npreset " + s.preset + "\n";
  for (const auto& [key, value] : s.values) text += "value " + key + " " + value + "\n";
  return text;
}

}  // namespace cfear::study
