#pragma once
// Progress of a long run: a live line on a terminal (scans done, rate, ETA), redrawn with \r at
// most every 0.1 s; when stderr is a file or pipe (a Slurm or CI log), plain lines, one per
// tenth of the run and one after 30 s without a line, never one per scan; nothing with quiet.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace cfear::cli {

// When a plain (non-terminal) progress line is due: at the first update, when another tenth of
// `total` is done (the update that reaches it), and otherwise when `heartbeat_s` have passed
// since the last line, so a slow run still shows it is alive.
class PlainProgressSchedule {
 public:
  explicit PlainProgressSchedule(std::size_t total, double heartbeat_s = 30)
      : total_(total), heartbeat_s_(heartbeat_s) {}
  // Whether to print a line for `done` at `elapsed_s` since the start; true records it printed.
  bool due(std::size_t done, double elapsed_s);

 private:
  std::size_t total_;
  double heartbeat_s_;
  long long last_tenth_ = -1;
  std::size_t last_done_ = 0;
  double last_line_s_ = 0;
};

class Progress {
 public:
  // Writes to `out` (stderr; a test passes a file), live when `out` is a terminal.
  Progress(std::size_t total, std::string what, bool quiet, std::FILE* out = stderr);
  void update(std::size_t done);
  void finish();  // ends the live line
  double elapsed_s() const;

 private:
  std::size_t total_;
  std::string what_;
  bool quiet_;
  std::FILE* out_;
  bool tty_;
  PlainProgressSchedule plain_;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace cfear::cli
