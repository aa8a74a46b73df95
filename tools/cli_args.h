#pragma once
// Strict command-line parsing shared by the tools: every flag must be declared, an unknown
// flag or a bad value is an error (cfear::Error), never ignored. Every tool answers --help
// (also -h) with its usage and --version with the library version.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cfear {
class StagedFolder;
}

namespace cfear::cli {

class Args {
 public:
  // `flags_with_value` take one argument ("--k 12" or "--k=12"); `switches` take none.
  // --help, -h and --version are handled here: helpShown() is then true and the tool stops.
  Args(int argc, char** argv, const char* usage, const std::vector<std::string>& flags_with_value,
       const std::vector<std::string>& switches);
  bool helpShown() const { return help_shown_; }
  bool has(const std::string& flag) const { return values_.count(flag) > 0; }
  std::string text(const std::string& flag, const std::string& fallback) const;
  int integer(const std::string& flag, int fallback) const;
  // --seed: a whole number >= 0 (the simulator's seed), or `fallback`.
  std::uint32_t seed(int fallback = 7) const;
  double number(const std::string& flag, double fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
  bool help_shown_ = false;
};

// Makes glibc keep multi-megabyte blocks in the heap instead of mapping them afresh for
// every scan (halves the time to decode a scan). runTool calls it.
void keepLargeBuffersInTheHeap();

// "<tool>: <text>" on stderr: notices that are not errors.
void say(const std::string& text);
// One "note:" line per staging folder a killed run left beside the output (staged_folder.h).
void noteLeftovers(const StagedFolder& output);

// The tools' main(): runs `run` and turns any exception into one line
// "<tool>: error: <message>" on stderr with exit code 1.
int runTool(const char* tool, int (*run)(int, char**), int argc, char** argv);

}  // namespace cfear::cli
