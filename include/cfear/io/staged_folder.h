#pragma once
// An output folder that appears only when complete: results are written into a hidden
// staging folder and commit() moves them into place; if anything fails first, the staging
// folder is removed and the destination is as it was.
#include <filesystem>
#include <string>

namespace cfear {

class StagedFolder {
 public:
  // Throws cfear::Error if `folder` exists and is not an empty folder, unless `force`.
  StagedFolder(const std::string& folder, bool force);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  // Creates and returns the staging folder (call once, after validating the input).
  const std::filesystem::path& begin();
  const std::filesystem::path& stage() const { return stage_; }
  const std::filesystem::path& destination() const { return final_; }
  void commit();

 private:
  std::filesystem::path final_, stage_;
  bool final_existed_ = false, done_ = false;
};

}  // namespace cfear
