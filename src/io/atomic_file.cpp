#include "cfear/io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "cfear/error.h"
#include "cfear/io/input_file.h"

namespace cfear {

namespace {
std::string makeTempPath(const std::string& final_path) {
  // A hidden sibling that keeps the extension (OpenCV and PCL pick the encoder from it);
  // pid + counter keeps concurrent writers (tests run in parallel) apart.
  static std::atomic<unsigned> counter{0};
  const auto slash = final_path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : final_path.substr(0, slash + 1);
  const std::string file = slash == std::string::npos ? final_path : final_path.substr(slash + 1);
  return folder + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++) + "." +
         file;
}
}  // namespace

AtomicFile::AtomicFile(std::string final_path)
    : final_path_(std::move(final_path)), temp_path_(makeTempPath(final_path_)) {
  checkOutputFile(final_path_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_path_.c_str());
}

void AtomicFile::commit() {
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp_path_.c_str());
    throw Error(final_path_, "cannot write file (" + reason + ")");
  }
  committed_ = true;
}

void writeTextFileAtomically(const std::string& path,
                             const std::function<void(std::ostream&)>& write) {
  AtomicFile file(path);
  {
    std::ofstream out(file.tempPath());
    if (!out) throw Error(path, std::string("cannot create file (") + std::strerror(errno) + ")");
    write(out);
    out.close();  // a write the disk refused shows here at the latest
    if (!out) throw Error(path, "write failed (disk full?)");
  }
  file.commit();
}

}  // namespace cfear
