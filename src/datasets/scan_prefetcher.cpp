#include "cfear/datasets/scan_prefetcher.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

namespace cfear {

std::size_t defaultDecodeThreads() {
  const unsigned cores = std::thread::hardware_concurrency();  // 0 if unknown
  // The cores but one, and at least two: decoding (about 5 ms per Oxford scan) costs four to
  // eight times the odometry, so on two cores the odometry thread mostly waits, and a second
  // decoder uses that time (2,000 scans: 294-340 scans/s against 148-209 with one,
  // tools/time_folder.sh). At most eight: from about 4-6 cores the odometry is the limit.
  const std::size_t spare = cores > 1 ? cores - 1 : 1;
  return std::clamp<std::size_t>(spare, 2, 8);
}

ScanPrefetcher::ScanPrefetcher(const ScanSequence& sequence, std::size_t count, std::size_t threads,
                               std::size_t window)
    : sequence_(sequence), count_(count) {
  if (threads == 0) threads = defaultDecodeThreads();
  threads = std::min(threads, std::max<std::size_t>(count, 1));  // idle workers help nobody
  slots_.resize(window > 0 ? window : 2 * threads + 2);
  workers_.reserve(threads);
  try {
    for (std::size_t t = 0; t < threads; ++t) workers_.emplace_back([this] { work(); });
  } catch (...) {  // the system refused a thread: join those already running
    stop();
    throw;
  }
}

ScanPrefetcher::~ScanPrefetcher() { stop(); }

void ScanPrefetcher::stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  window_open_.notify_all();
  scan_ready_.notify_one();  // a consumer on another thread must not wait for a scan never read
  for (std::thread& worker : workers_)
    if (worker.joinable()) worker.join();
}

std::size_t ScanPrefetcher::delivered() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return next_delivery_;
}

void ScanPrefetcher::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    // A worker may claim index i only once scan i - window has been taken: its slot is free.
    window_open_.wait(lock, [this] {
      return stopping_ || next_claim_ >= count_ || next_claim_ < next_delivery_ + slots_.size();
    });
    if (stopping_ || next_claim_ >= count_) return;
    const std::size_t i = next_claim_++;
    lock.unlock();
    Slot filled;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      filled.scan = sequence_.read(i);
    } catch (...) {
      filled.failure = std::current_exception();
    }
    filled.read_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    filled.ready = true;
    lock.lock();
    slots_[i % slots_.size()] = std::move(filled);
    scan_ready_.notify_one();  // only the consumer waits on it
  }
}

PolarScan ScanPrefetcher::next(double* read_ms) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (next_delivery_ >= count_)
    throw std::out_of_range("ScanPrefetcher: all " + std::to_string(count_) +
                            " scans were handed out");
  Slot& slot = slots_[next_delivery_ % slots_.size()];
  scan_ready_.wait(lock, [&] { return slot.ready || stopping_; });
  if (!slot.ready)
    throw std::logic_error("ScanPrefetcher: scan " + std::to_string(next_delivery_) +
                           " was asked for after stop()");
  Slot taken = std::move(slot);
  slot = Slot{};
  ++next_delivery_;
  lock.unlock();
  window_open_.notify_all();
  if (read_ms) *read_ms = taken.read_ms;
  if (taken.failure) std::rethrow_exception(taken.failure);
  return std::move(*taken.scan);
}

}  // namespace cfear
