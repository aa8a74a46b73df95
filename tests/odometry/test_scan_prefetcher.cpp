// ScanPrefetcher: scans decoded ahead on worker threads arrive strictly in order, never more
// than the window ahead, a failed read at the index it belongs to, and an early stop joins
// the workers without decoding the rest. runLockstep gives the same trajectory whatever the
// number of decode threads.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <random>
#include <thread>

#include "cfear/datasets/scan_prefetcher.h"
#include "cfear/error.h"
#include "cfear/run/lockstep.h"
#include "cfear/sim/simulated_sequence.h"

namespace {

using cfear::PolarScan;
using cfear::ScanPrefetcher;

// Scans whose read sleeps a random 0-`max_delay_us` (fixed per index) and whose content is
// their index; it records how far ahead of the consumer each read starts and how many reads
// run at once, and throws at `failing_index`.
class FakeSequence : public cfear::ScanSequence {
 public:
  FakeSequence(std::size_t n, int max_delay_us, std::size_t failing_index = SIZE_MAX)
      : ScanSequence(cfear::DatasetKind::kOxford, "fake"), failing_index_(failing_index) {
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> delay(0, max_delay_us);
    for (std::size_t i = 0; i < n; ++i) {
      entries_.push_back({"", std::to_string(i), static_cast<std::int64_t>(i)});
      delay_us_.push_back(delay(rng));
    }
  }
  PolarScan read(std::size_t i) const override {
    const int running = ++running_;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      max_running_ = std::max(max_running_, running);
      const std::size_t asked = consumer_at.load();  // the index the consumer holds or asks for
      if (i > asked) max_ahead_ = std::max(max_ahead_, i - asked);
    }
    ++reads;
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us_[i]));
    --running_;
    if (i == failing_index_) throw cfear::Error("fake/" + std::to_string(i) + ".png", "corrupt");
    PolarScan scan;
    scan.name = std::to_string(i);
    scan.timestamp_us = static_cast<std::int64_t>(i);
    return scan;
  }
  std::size_t maxAhead() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return max_ahead_;
  }
  int maxRunning() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return max_running_;
  }
  mutable std::atomic<std::size_t> reads{0};
  std::atomic<std::size_t> consumer_at{0};  // set by the test before it asks for a scan

 private:
  std::size_t failing_index_;
  std::vector<int> delay_us_;
  mutable std::atomic<int> running_{0};
  mutable std::mutex mutex_;
  mutable std::size_t max_ahead_ = 0;
  mutable int max_running_ = 0;
};

cfear::sim::SimulationParams shortDrive(std::size_t scans) {
  cfear::sim::SimulationParams p;
  p.length_m = 200;
  p.max_scans = scans;
  p.seed = 3;
  return p;
}

TEST(ScanPrefetcher, SimulatedScansArriveInOrderAndEqualToDirectReads) {
  const cfear::sim::SimulatedSequence sequence(shortDrive(10));
  std::vector<PolarScan> direct;
  for (std::size_t i = 0; i < sequence.size(); ++i) direct.push_back(sequence.read(i));
  for (const std::size_t threads : {1u, 2u, 4u}) {
    ScanPrefetcher prefetcher(sequence, sequence.size(), threads);
    EXPECT_EQ(prefetcher.threads(), threads);
    EXPECT_EQ(prefetcher.window(), 2 * threads + 2);
    for (std::size_t i = 0; i < sequence.size(); ++i) {
      double read_ms = -1;
      const PolarScan scan = prefetcher.next(&read_ms);
      EXPECT_EQ(scan.name, direct[i].name) << threads << " threads, scan " << i;
      EXPECT_EQ(scan.timestamp_us, direct[i].timestamp_us);
      EXPECT_EQ(scan.azimuth_time_us, direct[i].azimuth_time_us);
      EXPECT_TRUE(scan.intensity == direct[i].intensity) << threads << " threads, scan " << i;
      EXPECT_GT(read_ms, 0.0);  // rendering a scan takes milliseconds
    }
    EXPECT_EQ(prefetcher.delivered(), sequence.size());
    EXPECT_THROW(prefetcher.next(), std::out_of_range);
  }
}

// A consumer that is slow for the first 20 scans (the workers fill the window and wait) and
// fast afterwards (it waits for the workers): in order, and never more than the window ahead.
TEST(ScanPrefetcher, RandomDelaysKeepTheOrderAndTheWindow) {
  for (const std::size_t threads : {1u, 2u, 4u}) {
    FakeSequence sequence(80, 1500);
    ScanPrefetcher prefetcher(sequence, sequence.size(), threads);
    for (std::size_t i = 0; i < sequence.size(); ++i) {
      sequence.consumer_at = i;
      const PolarScan scan = prefetcher.next();
      ASSERT_EQ(scan.name, std::to_string(i)) << threads << " threads";
      if (i < 20) std::this_thread::sleep_for(std::chrono::milliseconds(3));
    }
    // While the consumer holds scan i the workers may read up to scan i + window, no further;
    // the slow phase lets them get there.
    EXPECT_EQ(sequence.maxAhead(), prefetcher.window()) << threads << " threads";
    EXPECT_LE(sequence.maxRunning(), static_cast<int>(threads));
    if (threads > 1) {
      EXPECT_GT(sequence.maxRunning(), 1) << "the reads never overlapped";
    }
    EXPECT_EQ(sequence.reads.load(), sequence.size());  // each scan read once
  }
}

// A read that fails at scan 7 reaches the consumer when it asks for scan 7, after 0-6.
TEST(ScanPrefetcher, AFailedReadArrivesAtItsIndex) {
  for (const std::size_t threads : {1u, 2u, 4u}) {
    const FakeSequence sequence(30, 800, 7);
    ScanPrefetcher prefetcher(sequence, sequence.size(), threads);
    for (std::size_t i = 0; i < 7; ++i)
      ASSERT_EQ(prefetcher.next().name, std::to_string(i)) << threads << " threads";
    try {
      prefetcher.next();
      FAIL() << "scan 7 should have thrown";
    } catch (const cfear::Error& e) {
      EXPECT_STREQ(e.what(), "fake/7.png: corrupt");
    }
    EXPECT_EQ(prefetcher.next().name, "8");  // the failure belongs to scan 7 alone
  }
}

// Leaving after 3 of 1000 scans of up to 2 ms each: the workers are joined at once (reading
// the rest would take about 1 s per thread), having read at most the window beyond what was
// taken.
TEST(ScanPrefetcher, AnEarlyStopJoinsWithoutReadingTheRest) {
  for (const std::size_t threads : {1u, 2u, 4u}) {
    const FakeSequence sequence(1000, 2000);
    std::size_t window = 0;
    const auto t0 = std::chrono::steady_clock::now();
    {
      ScanPrefetcher prefetcher(sequence, sequence.size(), threads);
      window = prefetcher.window();
      for (int i = 0; i < 3; ++i) prefetcher.next();
    }  // the destructor stops
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LE(sequence.reads.load(), 3 + window) << threads << " threads";
    EXPECT_LT(ms, 500.0) << threads << " threads";
  }
  const FakeSequence sequence(1000, 2000);
  ScanPrefetcher prefetcher(sequence, sequence.size(), 2);
  prefetcher.next();
  prefetcher.stop();
  const std::size_t reads = sequence.reads.load();
  EXPECT_LE(reads, 1 + prefetcher.window());
  // Scans read before the stop may still be handed out; the first one never read is an error.
  std::size_t handed = 1;
  try {
    for (;; ++handed) prefetcher.next();
  } catch (const std::logic_error&) {
  }
  EXPECT_EQ(handed, reads);
}

// The odometry over a simulated drive: the same poses, bit for bit, with 1, 2 or 4 decode
// threads, and read_ms filled for every scan.
TEST(ScanPrefetcher, LockstepTrajectoryDoesNotDependOnTheDecodeThreads) {
  const cfear::sim::SimulatedSequence sequence(shortDrive(16));
  std::vector<cfear::ScanReport> reference;
  for (const std::size_t threads : {1u, 2u, 4u}) {
    cfear::RadarOdometry odometry(cfear::presetConfig("cfear-3-p2d"));
    cfear::LockstepRun run;
    run.odometry = &odometry;
    cfear::LockstepHooks hooks;
    hooks.decode_threads = threads;
    std::vector<double> read_ms;
    hooks.read_ms = &read_ms;
    ASSERT_EQ(cfear::runLockstep(sequence, sequence.size(), {&run}, hooks), sequence.size());
    ASSERT_EQ(read_ms.size(), sequence.size());
    for (const double ms : read_ms) EXPECT_GT(ms, 0.0);
    if (reference.empty()) {
      reference = run.reports;
      continue;
    }
    ASSERT_EQ(run.reports.size(), reference.size());
    for (std::size_t i = 0; i < reference.size(); ++i) {
      EXPECT_EQ(run.reports[i].pose.x_m, reference[i].pose.x_m) << threads << " threads, " << i;
      EXPECT_EQ(run.reports[i].pose.y_m, reference[i].pose.y_m) << threads << " threads, " << i;
      EXPECT_EQ(run.reports[i].pose.yaw_rad, reference[i].pose.yaw_rad) << threads << ", " << i;
    }
  }
}

}  // namespace
