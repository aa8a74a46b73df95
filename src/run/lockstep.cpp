#include "cfear/run/lockstep.h"

#include <chrono>

#include "cfear/datasets/scan_prefetcher.h"

namespace cfear {

std::size_t runLockstep(const ScanSequence& sequence, std::size_t scans,
                        const std::vector<LockstepRun*>& runs, const LockstepHooks& hooks) {
  for (LockstepRun* run : runs) {
    run->ms_per_scan.clear();
    run->reports.clear();
    run->fallbacks = 0;
    run->error.clear();
    run->failure = nullptr;
  }
  if (scans == 0) return 0;
  if (hooks.read_ms) hooks.read_ms->assign(scans, 0.0);
  // Leaving early (a stop, every pipeline failed, an exception) joins its workers on the way
  // out without decoding the rest.
  ScanPrefetcher prefetcher(sequence, scans, hooks.decode_threads);
  std::size_t done = 0;
  for (std::size_t i = 0; i < scans; ++i) {
    if (hooks.should_stop && hooks.should_stop()) break;
    double read_ms = 0;
    const PolarScan scan = prefetcher.next(&read_ms);
    if (hooks.read_ms) (*hooks.read_ms)[i] = read_ms;
    for (LockstepRun* run : runs) {
      if (run->failure) continue;
      try {
        const auto t0 = std::chrono::steady_clock::now();
        ScanReport r = run->odometry->process(scan);
        r.decode_ms = read_ms;  // on a decode thread, shared by every pipeline
        run->ms_per_scan.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        run->reports.push_back(r);
        run->fallbacks += r.fallback;
      } catch (const std::exception& e) {
        run->error = "stopped at scan " + std::to_string(i) + ": " + e.what();
        run->failure = std::current_exception();
      }
    }
    ++done;
    if (hooks.after_scan) hooks.after_scan(i, scan);
    bool all_failed = true;  // then decoding the rest would be work for nobody
    for (const LockstepRun* run : runs) all_failed = all_failed && run->failure != nullptr;
    if (all_failed) break;
  }
  if (hooks.read_ms) hooks.read_ms->resize(done);
  return done;
}

}  // namespace cfear
