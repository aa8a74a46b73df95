#pragma once
// Where the real data is, and a uniform skip when it is absent (a user's fresh clone has no
// ../shared). CFEAR_DATA_DIR in the environment overrides the compiled-in location.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include "cfear/error.h"

namespace cfear::test {

inline std::string sharedDataDir() {
  const char* env = std::getenv("CFEAR_DATA_DIR");
  return env && *env ? env : CFEAR_SHARED_DATA_DIR;
}

inline std::string dataPath(const std::string& relative) {
  return sharedDataDir() + "/" + relative;
}

inline bool haveData(const std::string& relative) {
  return std::filesystem::exists(dataPath(relative));
}

// The message of the cfear::Error that `f` throws, or "no error".
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const cfear::Error& e) {
    return e.what();
  }
  return "no error";
}

// A fresh folder per call, removed by the caller's TempFolder.
struct TempFolder {
  std::filesystem::path path;
  explicit TempFolder(const std::string& tag) {
    static int counter = 0;
    path =
        std::filesystem::temp_directory_path() /
        ("cfear_test_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string str() const { return path.string(); }
};

#ifdef CFEAR_TOOLS_DIR  // defined for tests built with the tools (tests/tools)
// Runs one of the built tools with `args` (and, with no_display, without DISPLAY), capturing
// its exit code, standard output and standard error.
struct ToolResult {
  int code;
  std::string out, err;
};

inline ToolResult runTool(const std::string& tool, const std::string& args,
                          bool no_display = false) {
  TempFolder log("toollog");
  const std::string o = (log.path / "out").string(), e = (log.path / "err").string();
  const std::string cmd = std::string(no_display ? "env -u DISPLAY " : "") + CFEAR_TOOLS_DIR + "/" +
                          tool + " " + args + " > " + o + " 2> " + e;
  const int status = std::system(cmd.c_str());
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  return {WEXITSTATUS(status), slurp(o), slurp(e)};
}
#endif

}  // namespace cfear::test

#define CFEAR_REQUIRE_DATA(relative)                                               \
  do {                                                                             \
    if (!cfear::test::haveData(relative))                                          \
      GTEST_SKIP() << "real data not found at " << cfear::test::dataPath(relative) \
                   << " (place ../shared/data beside the project): skipping";      \
  } while (0)
