#pragma once
// Progress of a long run: a live line on a terminal (scans done, rate, ETA), a line every
// 10 % when stderr is a file or pipe, nothing with quiet.
#include <chrono>
#include <cstddef>
#include <string>

namespace cfear::cli {

class Progress {
 public:
  Progress(std::size_t total, std::string what, bool quiet);
  void update(std::size_t done);
  void finish();  // ends the live line
  double elapsed_s() const;

 private:
  std::size_t total_;
  std::string what_;
  bool quiet_, tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace cfear::cli
