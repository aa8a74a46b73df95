#include "cfear/io/input_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "cfear/error.h"

namespace cfear {

namespace fs = std::filesystem;

namespace {

std::string kindOf(const fs::file_status& status) {
  switch (status.type()) {
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::symlink:
      return "a symbolic link";
    case fs::file_type::character:
    case fs::file_type::block:
      return "a device";
    case fs::file_type::fifo:
      return "a pipe";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

void checkNoNul(const std::string& path) {
  if (path.find('\0') != std::string::npos)
    throw Error(path.substr(0, path.find('\0')) + "\\0...", "a path may not hold a NUL character");
}

}  // namespace

std::uintmax_t checkInputFile(const std::string& path, const std::string& what,
                              std::uintmax_t max_bytes) {
  checkNoNul(path);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw Error(path, "cannot open " + what + " (no such file)");
  if (!fs::is_regular_file(status))
    throw Error(path, "cannot read " + what + ": " + kindOf(status) + ", not a file");
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (ec) throw Error(path, "cannot read " + what + " (" + ec.message() + ")");
  if (bytes > max_bytes)
    throw Error(path, what + " of " + std::to_string(bytes) + " bytes, over the limit of " +
                          std::to_string(max_bytes));
  return bytes;
}

std::ifstream openInputFile(const std::string& path, const std::string& what,
                            std::uintmax_t max_bytes, bool binary) {
  checkInputFile(path, what, max_bytes);
  std::ifstream in(path, binary ? std::ios::in | std::ios::binary : std::ios::in);
  if (!in) throw Error(path, "cannot open " + what + " (" + std::strerror(errno) + ")");
  if (!binary) {  // a UTF-8 byte order mark (Windows editors write one) is not text
    char mark[3] = {};
    if (!in.read(mark, 3) || mark[0] != '\xEF' || mark[1] != '\xBB' || mark[2] != '\xBF') {
      in.clear();
      in.seekg(0);
    }
  }
  return in;
}

void checkOutputFile(const std::string& path) {
  checkNoNul(path);
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  if (ec || !fs::exists(status) || fs::is_regular_file(status)) return;
  throw Error(path, "is " + kindOf(status) + ": not replaced by the output file");
}

}  // namespace cfear
