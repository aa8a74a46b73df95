#pragma once
// Every file the core reads is opened here: a path that holds a NUL (it would be cut there),
// a folder, a device (/dev/zero never ends), a pipe or a file over its size limit is refused
// with one line naming it, instead of reading as empty or without end.
#include <cstdint>
#include <fstream>
#include <string>

namespace cfear {

// Limits of what a reader takes (docs/reliability.md): larger is a wrong file, not input.
constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{1} << 30;      // trajectories, CSV
constexpr std::uintmax_t kMaxSettingsFileBytes = std::uintmax_t{1} << 20;  // study, config
constexpr std::uintmax_t kMaxScanFileBytes = std::uintmax_t{1} << 28;      // one radar scan

// Throws cfear::Error naming `path` unless it names an existing regular file (or a symbolic
// link to one) of at most `max_bytes`; returns its size. `what` says what the file is for.
std::uintmax_t checkInputFile(const std::string& path, const std::string& what,
                              std::uintmax_t max_bytes = kMaxTextFileBytes);

// checkInputFile, then opens it (binary or text; text skips a UTF-8 byte order mark); throws
// cfear::Error if it cannot.
std::ifstream openInputFile(const std::string& path, const std::string& what,
                            std::uintmax_t max_bytes = kMaxTextFileBytes, bool binary = false);

// Throws cfear::Error naming `path` if it holds a NUL, or names something that exists and is
// not a regular file (a symbolic link, a device, a folder): an atomic write renames over its
// destination and would replace such a thing with a file.
void checkOutputFile(const std::string& path);

}  // namespace cfear
