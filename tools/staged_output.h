#pragma once
// An output folder that appears only when complete: the tool writes into a hidden staging
// folder and commit() moves it into place; if the tool fails or is interrupted first, the
// staging folder is removed and the destination is as it was.
#include <filesystem>
#include <string>

namespace cfear::cli {

class StagedOutput {
 public:
  // Throws cfear::Error if `folder` exists and is not an empty folder, unless `force`.
  StagedOutput(const std::string& folder, bool force);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  // Creates and returns the staging folder (call once, after validating the input).
  const std::filesystem::path& begin();
  const std::filesystem::path& stage() const { return stage_; }
  const std::filesystem::path& destination() const { return final_; }
  void commit();

 private:
  std::filesystem::path final_, stage_;
  bool final_existed_ = false, done_ = false;
};

}  // namespace cfear::cli
