#pragma once
// Output files appear complete or not at all: everything is written to a temporary
// sibling and renamed over the destination on commit(). rename(2) within one folder
// is atomic, so a crash, Ctrl-C or error never leaves a half-written result.
#include <functional>
#include <iosfwd>
#include <string>

namespace cfear {

class AtomicFile {
 public:
  explicit AtomicFile(std::string final_path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Where the writer must put the content (same folder as the final path).
  const std::string& tempPath() const { return temp_path_; }
  const std::string& finalPath() const { return final_path_; }
  // Renames the temporary file onto the final path; throws cfear::Error on failure.
  void commit();

 private:
  std::string final_path_;
  std::string temp_path_;
  bool committed_ = false;
};

// Writes a text file atomically through `write`; throws cfear::Error naming the file.
void writeTextFileAtomically(const std::string& path,
                             const std::function<void(std::ostream&)>& write);

}  // namespace cfear
