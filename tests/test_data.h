#pragma once
// Where the real data is, and a uniform skip when it is absent (a user's fresh clone has no
// ../shared). CFEAR_DATA_DIR in the environment overrides the compiled-in location.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace cfear::test {

inline std::string sharedDataDir() {
  const char* env = std::getenv("CFEAR_DATA_DIR");
  return env && *env ? env : CFEAR_SHARED_DATA_DIR;
}

inline std::string dataPath(const std::string& relative) { return sharedDataDir() + "/" + relative; }

inline bool haveData(const std::string& relative) {
  return std::filesystem::exists(dataPath(relative));
}

// A fresh folder per call, removed by the caller's TempFolder.
struct TempFolder {
  std::filesystem::path path;
  explicit TempFolder(const std::string& tag) {
    static int counter = 0;
    path = std::filesystem::temp_directory_path() /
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

}  // namespace cfear::test

#define CFEAR_REQUIRE_DATA(relative)                                                   \
  do {                                                                                 \
    if (!cfear::test::haveData(relative))                                              \
      GTEST_SKIP() << "real data not found at " << cfear::test::dataPath(relative)     \
                   << " (place ../shared/data beside the project): skipping";          \
  } while (0)
