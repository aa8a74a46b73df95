#include "progress.h"

#include <unistd.h>

namespace cfear::cli {

bool PlainProgressSchedule::due(std::size_t done, double elapsed_s) {
  if (total_ == 0) return false;
  const long long tenth = static_cast<long long>(10 * done / total_);
  const bool next_tenth = tenth != last_tenth_;
  const bool heartbeat = done != last_done_ && elapsed_s - last_line_s_ >= heartbeat_s_;
  if (!next_tenth && !heartbeat) return false;
  last_tenth_ = tenth;
  last_done_ = done;
  last_line_s_ = elapsed_s;
  return true;
}

Progress::Progress(std::size_t total, std::string what, bool quiet, std::FILE* out)
    : total_(total),
      what_(std::move(what)),
      quiet_(quiet),
      out_(out),
      tty_(::isatty(::fileno(out)) != 0),
      plain_(total),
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
  if (tty_) {
    if (done != total_ && now - last_print_ < std::chrono::milliseconds(100)) return;
    last_print_ = now;
    std::fprintf(out_, "\r%s %zu/%zu (%3.0f%%)  %.1f Hz  ETA %.0f s   ", what_.c_str(), done,
                 total_, 100.0 * done / total_, rate, eta);
  } else if (plain_.due(done, elapsed)) {
    std::fprintf(out_, "%s %zu/%zu (%.0f%%)  %.1f Hz  ETA %.0f s\n", what_.c_str(), done, total_,
                 100.0 * done / total_, rate, eta);
  } else {
    return;
  }
  std::fflush(out_);
}

void Progress::finish() {
  if (!quiet_ && tty_) std::fprintf(out_, "\n");
}

}  // namespace cfear::cli
