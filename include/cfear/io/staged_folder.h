#pragma once
// An output folder that appears only when complete: results are written into a staging
// folder ("<folder>.partial.<host>.<pid>" beside it, or hidden inside it when it already
// exists) and commit() moves them into place; if anything fails first, the staging folder is
// removed and the destination is as it was. While a run is in progress its files (scans.csv
// row by row) can be read in the staging folder.
//
// A staging folder left by a run that was killed (SIGKILL, a node lost) is found and named
// by the next run on the same destination (leftovers()); one whose process is still running
// on this host means two runs would write the same results, and is refused; one made on
// another host (a shared file system) is named as possibly running, and left alone.
//
// commit() writes a manifest (.cfear_files, one file name per line) into the folder. When a
// later run overwrites the folder (--force), every file the previous manifest lists that the
// new run does not write is removed, so a folder never mixes the results of two runs (a stale
// drift.txt beside a new trajectory); files the manifest does not list are the user's and stay.
#include <filesystem>
#include <string>
#include <vector>

namespace cfear {

class StagedFolder {
 public:
  // Throws cfear::Error if `folder` exists and is not an empty folder, unless `force`, or if
  // another process on this host is writing it.
  StagedFolder(const std::string& folder, bool force);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  // Creates and returns the staging folder (call once, after validating the input).
  const std::filesystem::path& begin();
  const std::filesystem::path& stage() const { return stage_; }
  const std::filesystem::path& destination() const { return final_; }
  // One line per staging folder left by a killed run: where it is and whose it was.
  const std::vector<std::string>& leftovers() const { return leftovers_; }
  // The staging folders among them whose process on this host is gone: a caller that owns
  // the destination (a study's job folders) may remove them.
  const std::vector<std::filesystem::path>& deadStages() const { return dead_stages_; }
  void commit();

  static constexpr const char* kManifest = ".cfear_files";
  // Every staging folder of `folder` (beside it and hidden inside it), whoever made it.
  static std::vector<std::filesystem::path> stagesOf(const std::filesystem::path& folder);

 private:
  std::filesystem::path final_, stage_;
  bool final_existed_ = false, done_ = false;
  std::vector<std::string> leftovers_;
  std::vector<std::filesystem::path> dead_stages_;
};

}  // namespace cfear
