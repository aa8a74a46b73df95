#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace cfear::cli {

Progress::Progress(std::size_t total, std::string what, bool quiet)
    : total_(total),
      what_(std::move(what)),
      quiet_(quiet),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(std::size_t done) {
  if (quiet_ || total_ == 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
  const int decile = static_cast<int>(10 * done / total_);
  if (tty_) {
    if (done != total_ && now - last_print_ < std::chrono::milliseconds(100)) return;
    last_print_ = now;
    std::fprintf(stderr, "\r%s %zu/%zu (%3.0f%%)  %.1f Hz  ETA %.0f s   ", what_.c_str(), done,
                 total_, 100.0 * done / total_, rate, eta);
  } else if (decile != last_decile_) {
    last_decile_ = decile;
    std::fprintf(stderr, "%s %zu/%zu (%d%%)  %.1f Hz  ETA %.0f s\n", what_.c_str(), done, total_,
                 10 * decile, rate, eta);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (!quiet_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace cfear::cli
