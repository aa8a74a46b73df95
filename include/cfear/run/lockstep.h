#pragma once
// Several odometry pipelines run in lockstep over one scan sequence: every pipeline sees the
// identical scans, each decoded once, ahead of the pipelines on worker threads
// (cfear/datasets/scan_prefetcher.h) while the current one is processed. Each process() call is
// timed on its own (wall time, single thread). A pipeline that throws stops there and keeps its
// error; the others go on (when none is left, the run ends after that scan: decoding the rest would
// be work for nobody). One pipeline is how cfear_odometry runs a sequence; many are how
// cfear_compare compares registrations.
#include <cstddef>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "cfear/datasets/scan_sequence.h"
#include "cfear/odometry/radar_odometry.h"

namespace cfear {

struct LockstepRun {
  RadarOdometry* odometry = nullptr;
  // Filled by runLockstep:
  std::vector<double> ms_per_scan;  // wall time of each process() call
  std::vector<ScanReport> reports;  // one per processed scan
  std::size_t fallbacks = 0;        // scans whose registration failed or was implausible
  std::string error;                // "stopped at scan i: ..." if the pipeline threw
  std::exception_ptr failure;       // what it threw
};

struct LockstepHooks {
  // Called after every scan with the scan and its index (progress, per-scan output).
  std::function<void(std::size_t index, const PolarScan& scan)> after_scan;
  // Polled before every scan: true ends the run early (Ctrl-C).
  std::function<bool()> should_stop;
  // If set, receives the wall time of each scan's read() (decoding, or rendering a
  // simulated scan), in ms: what running settings in lockstep saves.
  std::vector<double>* read_ms = nullptr;
  // Worker threads decoding scans ahead; 0: defaultDecodeThreads() (the cores but one, 2-8). The
  // results do not depend on it: the pipelines see the same scans in the same order.
  std::size_t decode_threads = 0;
};

// Scans [0, scans) of `sequence`; returns how many were processed. A scan that cannot be
// decoded throws cfear::Error out of here, as the sequence reports it.
std::size_t runLockstep(const ScanSequence& sequence, std::size_t scans,
                        const std::vector<LockstepRun*>& runs, const LockstepHooks& hooks = {});

}  // namespace cfear
