#include "cfear/io/staged_folder.h"

#include <unistd.h>

#include "cfear/error.h"

namespace fs = std::filesystem;

namespace cfear {

StagedFolder::StagedFolder(const std::string& folder, bool force) : final_(folder) {
  std::error_code ec;
  final_existed_ = fs::exists(final_, ec);
  if (!final_existed_) return;
  if (!fs::is_directory(final_, ec))
    throw Error(final_.string(), "output exists and is not a folder");
  if (!fs::is_empty(final_, ec) && !force)
    throw Error(final_.string(), "output folder is not empty (use --force to overwrite)");
}

StagedFolder::~StagedFolder() {
  std::error_code ec;
  if (!done_ && !stage_.empty()) fs::remove_all(stage_, ec);
}

const fs::path& StagedFolder::begin() {
  const std::string tag = ".partial." + std::to_string(::getpid());
  stage_ = final_existed_ ? final_ / ("." + final_.filename().string() + tag)
                          : fs::path(final_.string() + tag);
  std::error_code ec;
  if (!final_existed_ && final_.has_parent_path()) fs::create_directories(final_.parent_path(), ec);
  fs::create_directories(stage_, ec);
  if (ec) throw Error(stage_.string(), "cannot create folder (" + ec.message() + ")");
  return stage_;
}

void StagedFolder::commit() {
  std::error_code ec;
  if (!final_existed_) {
    fs::rename(stage_, final_, ec);
  } else {
    for (const auto& item : fs::directory_iterator(stage_)) {
      const fs::path target = final_ / item.path().filename();
      if (fs::is_directory(target) && item.is_directory()) fs::remove_all(target, ec);
      fs::rename(item.path(), target, ec);
      if (ec) break;
    }
    if (!ec) fs::remove(stage_, ec);
  }
  if (ec) throw Error(final_.string(), "cannot move the output into place (" + ec.message() + ")");
  done_ = true;
}

}  // namespace cfear
