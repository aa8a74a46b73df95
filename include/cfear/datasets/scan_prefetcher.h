#pragma once
// Decodes the scans of a sequence ahead of their consumer on long-lived worker threads and
// hands them out strictly in order. Decoding an Oxford PNG (about 4.5 ms) costs several times
// the odometry of a scan (1-2 ms), so one thread decoding one scan ahead leaves the pipeline
// waiting for the decoder; several workers keep it fed.
//
// At most `window` scans are claimed by a worker and not yet taken by the consumer (being
// decoded or decoded and waiting), so memory stays bounded however far the workers could run
// ahead. ScanSequence::read must be safe to call concurrently on one const object: every
// reader in this library is (each read decodes into its own buffers).
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "cfear/datasets/scan_sequence.h"

namespace cfear {

// The decode threads used when none are asked for: the machine's cores minus one for the
// consumer (the odometry), at least two (the consumer mostly waits for the decoders) and at
// most eight (beyond, the odometry is the limit).
std::size_t defaultDecodeThreads();

class ScanPrefetcher {
 public:
  // Scans [0, count) of `sequence`, which must outlive the prefetcher. `threads` 0 means
  // defaultDecodeThreads(); `window` 0 means 2 * threads + 2 (each worker can hold one scan
  // ready and be decoding the next, and the consumer never waits on a slot that just freed).
  ScanPrefetcher(const ScanSequence& sequence, std::size_t count, std::size_t threads = 0,
                 std::size_t window = 0);
  ~ScanPrefetcher();  // stop()
  ScanPrefetcher(const ScanPrefetcher&) = delete;
  ScanPrefetcher& operator=(const ScanPrefetcher&) = delete;

  // The next scan in order (0, 1, ...), waiting for it if need be. Rethrows what read() threw
  // for that index, exactly when that index is asked for. `read_ms`, if set, receives the wall
  // time of its read() on the worker. Throws std::out_of_range after the last scan, and
  // std::logic_error after stop() for a scan that was not read before it.
  PolarScan next(double* read_ms = nullptr);
  // How many scans next() has handed out (or rethrown).
  std::size_t delivered() const;
  std::size_t threads() const { return workers_.size(); }
  std::size_t window() const { return slots_.size(); }
  // Ends early: no new read starts, the reads under way finish and the workers are joined.
  void stop();

 private:
  struct Slot {
    bool ready = false;
    std::optional<PolarScan> scan;
    std::exception_ptr failure;
    double read_ms = 0;
  };
  void work();

  const ScanSequence& sequence_;
  const std::size_t count_;
  mutable std::mutex mutex_;
  std::condition_variable scan_ready_;   // a worker filled a slot
  std::condition_variable window_open_;  // the consumer freed a slot, or stop
  std::vector<Slot> slots_;              // scan i lives in slot i % window
  std::size_t next_claim_ = 0;           // the next index a worker will read
  std::size_t next_delivery_ = 0;        // the next index next() hands out
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace cfear
