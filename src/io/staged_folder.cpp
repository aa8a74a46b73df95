#include "cfear/io/staged_folder.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <set>
#include <sstream>

#include "cfear/error.h"
#include "cfear/io/atomic_file.h"

namespace fs = std::filesystem;

namespace cfear {

namespace {

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0 || !name[0]) return "host";
  for (char* c = name; *c; ++c)
    if (*c == '.' || *c == '/') *c = '_';  // keeps the tag one path component with one meaning
  return name;
}

// When process `pid` started, in seconds since the epoch (Linux /proc); < 0 when unknown.
double processStart_s(long pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat"), boot("/proc/stat");
  std::string text, word;
  if (!std::getline(stat, text)) return -1;
  const auto paren = text.rfind(')');  // the command name may hold spaces and parentheses
  if (paren == std::string::npos) return -1;
  std::istringstream fields(text.substr(paren + 2));
  for (int field = 3; field < 22 && fields >> word; ++field) {
  }
  unsigned long long ticks = 0;
  if (!(fields >> ticks)) return -1;  // field 22: start time in clock ticks after boot
  double boot_s = -1;
  while (boot >> word)
    if (word == "btime" && boot >> boot_s) break;
  const long hz = ::sysconf(_SC_CLK_TCK);
  return boot_s < 0 || hz <= 0 ? -1 : boot_s + static_cast<double>(ticks) / hz;
}

// Whether the process named in a stage of this host may still be writing it: it runs, and it
// did not start after the stage was last written to (then its pid was reused by another
// program, which must not block the folder for ever).
bool writerAlive(long pid, const fs::path& stage) {
  if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM)) return false;
  const double started_s = processStart_s(pid);
  struct stat written {};
  if (started_s < 0 || ::stat(stage.c_str(), &written) != 0) return true;
  return started_s <= static_cast<double>(written.st_mtime) + 2.0;  // both rounded
}

std::string stageTag() { return ".partial." + hostName() + "." + std::to_string(::getpid()); }

std::set<std::string> readManifest(const fs::path& folder) {
  std::set<std::string> names;
  std::ifstream in(folder / StagedFolder::kManifest);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.find('/') == std::string::npos && line != "." && line != "..")
      names.insert(line);
  return names;
}

}  // namespace

// The staging folders of earlier runs for `final`: beside it, and hidden inside it.
std::vector<fs::path> StagedFolder::stagesOf(const fs::path& final) {
  std::vector<fs::path> found;
  std::error_code ec;
  const fs::path parent = final.has_parent_path() ? final.parent_path() : fs::path(".");
  const std::string beside = final.filename().string() + ".partial.";
  for (const auto& item : fs::directory_iterator(parent, ec))
    if (item.path().filename().string().rfind(beside, 0) == 0) found.push_back(item.path());
  const std::string inside = "." + final.filename().string() + ".partial.";
  if (fs::is_directory(final, ec))
    for (const auto& item : fs::directory_iterator(final, ec))
      if (item.path().filename().string().rfind(inside, 0) == 0) found.push_back(item.path());
  return found;
}

StagedFolder::StagedFolder(const std::string& folder, bool force) : final_(folder) {
  std::error_code ec;
  if (final_.filename().empty() || final_.filename() == ".")
    final_ = fs::absolute(final_).lexically_normal().parent_path();  // "out/" and "out/."
  final_existed_ = fs::exists(final_, ec);
  if (final_existed_ && !fs::is_directory(final_, ec))
    throw Error(final_.string(), "output exists and is not a folder");
  const std::string host = hostName();
  for (const fs::path& stage : stagesOf(final_)) {
    // <name>.partial.<host>.<pid>: the pid is the last component, the host the one before.
    const std::string tag = stage.filename().string();
    const auto dot = tag.find_last_of('.');
    const std::string pid_text = tag.substr(dot + 1);
    const std::string rest = tag.substr(0, dot);
    const std::string stage_host = rest.substr(rest.find_last_of('.') + 1);
    const long pid = std::strtol(pid_text.c_str(), nullptr, 10);
    if (stage_host == host && writerAlive(pid, stage))
      throw Error(final_.string(), "another run (process " + pid_text +
                                       ") is writing this folder; its files are in " +
                                       stage.string());
    if (stage_host == host) dead_stages_.push_back(stage);
    if (stage_host == host)
      leftovers_.push_back(stage.string() + " was left by a run that did not finish (process " +
                           pid_text + " on " + stage_host +
                           "); its files are kept there for you to read or remove");
    else  // a shared file system: that process cannot be asked from here
      leftovers_.push_back(stage.string() + " belongs to process " + pid_text + " on host " +
                           stage_host + ", which may still be running; it is left as it is");
  }
  bool has_results = false;
  if (final_existed_)
    for (const auto& item : fs::directory_iterator(final_, ec))
      has_results = has_results || item.path().filename().string().rfind(
                                       "." + final_.filename().string() + ".partial.", 0) != 0;
  if (has_results && !force)
    throw Error(final_.string(), "output folder is not empty (use --force to overwrite)");
}

StagedFolder::~StagedFolder() {
  std::error_code ec;
  if (!done_ && !stage_.empty()) fs::remove_all(stage_, ec);
}

const fs::path& StagedFolder::begin() {
  stage_ = final_existed_ ? final_ / ("." + final_.filename().string() + stageTag())
                          : fs::path(final_.string() + stageTag());
  std::error_code ec;
  if (!final_existed_ && final_.has_parent_path()) fs::create_directories(final_.parent_path(), ec);
  fs::create_directories(stage_, ec);
  if (ec) throw Error(stage_.string(), "cannot create folder (" + ec.message() + ")");
  return stage_;
}

void StagedFolder::commit() {
  std::set<std::string> written;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(stage_, ec))
    written.insert(item.path().filename().string());
  if (ec) throw Error(stage_.string(), "cannot read the staged results (" + ec.message() + ")");
  writeTextFileAtomically((stage_ / kManifest).string(), [&](std::ostream& out) {
    for (const auto& name : written) out << name << '\n';
  });
  if (final_existed_) {  // what would stop the moves halfway is refused before the first
    for (const auto& item : fs::directory_iterator(stage_, ec)) {
      const fs::path target = final_ / item.path().filename();
      std::error_code missing;
      const fs::file_status there = fs::symlink_status(target, missing);
      if (fs::exists(there) && fs::is_directory(there) != item.is_directory())
        throw Error(target.string(),
                    std::string("is ") + (fs::is_directory(there) ? "a folder" : "not a folder") +
                        " where the run writes " + (item.is_directory() ? "a folder" : "a file") +
                        "; nothing was moved");
    }
  }
  if (!final_existed_) {
    fs::rename(stage_, final_, ec);
  } else {
    for (const auto& stale : readManifest(final_))
      if (!written.count(stale)) fs::remove_all(final_ / stale, ec);
    ec.clear();
    for (const auto& item : fs::directory_iterator(stage_, ec)) {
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
