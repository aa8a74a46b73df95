#include "cli_args.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <cstdlib>

#include "cfear/error.h"
#include "cfear/io/staged_folder.h"
#include "cfear/version.h"

namespace cfear::cli {

namespace {
const char* g_tool = "cfear";  // set by runTool, for --version
}  // namespace

Args::Args(int argc, char** argv, const char* usage,
           const std::vector<std::string>& flags_with_value,
           const std::vector<std::string>& switches) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(usage, stdout);
      help_shown_ = true;
      return;
    }
    if (arg == "--version") {
      std::printf("%s %s\n", g_tool, versionString());
      help_shown_ = true;
      return;
    }
  }
  auto known = [](const std::vector<std::string>& list, const std::string& f) {
    return std::find(list.begin(), list.end(), f) != list.end();
  };
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.size() < 2 || arg.compare(0, 2, "--") != 0 || arg == "--") {
      if (arg.size() > 1 && arg[0] == '-' && arg != "-")
        throw Error("", "unknown option '" + arg + "' (see --help)");
      positional_.push_back(arg);
      continue;
    }
    std::string value;
    const auto eq = arg.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    }
    if (known(switches, arg)) {
      if (inline_value) throw Error("", "option '" + arg + "' takes no value");
      values_[arg] = "1";
    } else if (known(flags_with_value, arg)) {
      if (!inline_value) {
        if (i + 1 >= argc) throw Error("", "option '" + arg + "' needs a value");
        value = argv[++i];
      }
      values_[arg] = value;
    } else {
      throw Error("", "unknown option '" + arg + "' (see --help)");
    }
  }
}

std::string Args::text(const std::string& flag, const std::string& fallback) const {
  const auto it = values_.find(flag);
  return it == values_.end() ? fallback : it->second;
}

std::uint32_t Args::seed(int fallback) const {
  const int value = integer("--seed", fallback);
  if (value < 0) throw Error("", "--seed must not be negative (got " + std::to_string(value) + ")");
  return static_cast<std::uint32_t>(value);
}

int Args::integer(const std::string& flag, int fallback) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(it->second.c_str(), &end, 10);
  if (it->second.empty() || *end != '\0' || errno == ERANGE || v < -1000000000 || v > 1000000000)
    throw Error("", "option '" + flag + "' needs a whole number, got '" + it->second + "'");
  return static_cast<int>(v);
}

double Args::number(const std::string& flag, double fallback) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw Error("", "option '" + flag + "' needs a number, got '" + it->second + "'");
  return v;
}

void keepLargeBuffersInTheHeap() {
#if defined(__GLIBC__)
  // glibc serves every allocation above 128 KiB with a fresh mmap and returns it on free,
  // so each decoded 1.5 MB scan (the PNG bytes, OpenCV's image, the PolarScan) page-faults
  // its memory in again: decoding an Oxford scan took 20 ms instead of OpenCV's 10 ms.
  // Keeping such blocks in the heap lets the next scan reuse them.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
}

void say(const std::string& text) { std::fprintf(stderr, "%s: %s\n", g_tool, text.c_str()); }

void noteLeftovers(const StagedFolder& output) {
  for (const auto& leftover : output.leftovers()) say("note: " + leftover);
}

int runTool(const char* tool, int (*run)(int, char**), int argc, char** argv) {
  g_tool = tool;
  keepLargeBuffersInTheHeap();
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
    return 1;
  }
}

}  // namespace cfear::cli
