// Issue 14's "no allocation in the per-scan loop": once the keyframe FIFO is full and the
// buffers have grown to their working size, RadarOdometry::process allocates nothing on the
// heap but the growth of its own trajectory (one pose per scan, a vector that doubles) and,
// on the rare keyframe with more surface points than its recycled buffers held, that. This
// binary counts every operator new of the process (its own executable, so the counting
// replaces the global allocator for these tests only).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "cfear/odometry/radar_odometry.h"
#include "cfear/sim/simulated_sequence.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// The replacements pair malloc with free on purpose; GCC, inlining them into gtest's
// `new TestClass`, takes the free for a mismatch with operator new.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

TEST(NoAllocation, PerScanLoopAllocatesOnlyTheTrajectoryGrowth) {
  cfear::sim::SimulationParams sim;
  sim.length_m = 500;
  const cfear::sim::SimulatedSequence sequence(sim);
  std::vector<cfear::PolarScan> scans;
  for (std::size_t i = 0; i < std::min<std::size_t>(sequence.size(), 220); ++i)
    scans.push_back(sequence.read(i));
  for (const char* preset : {"cfear-3-p2d", "cfear-ctf-s10", "cfear-2"}) {
    cfear::RadarOdometry odometry(cfear::presetConfig(preset));
    for (std::size_t i = 0; i < 100; ++i) odometry.process(scans[i]);  // warm: FIFO full
    int keyframes = 0, keyframes_allocating = 0, others_allocating = 0;
    for (std::size_t i = 100; i < scans.size(); ++i) {
      const long before = g_allocations.load();
      const cfear::ScanReport r = odometry.process(scans[i]);
      const long made = g_allocations.load() - before;
      if (r.keyframe) {
        // The recycled keyframe's buffers grow only when a scan has more surface points
        // than any before it in that buffer: rare once warm.
        ++keyframes;
        keyframes_allocating += made > 0;
        EXPECT_LE(made, 3) << preset << " scan " << i;
      } else {
        // Only the trajectory (one pose per scan) may grow: it doubles at 128 poses.
        others_allocating += made > 0;
        EXPECT_LE(made, 1) << preset << " scan " << i;
      }
    }
    EXPECT_GT(keyframes, 20) << preset << ": the FIFO must turn over, or recycling is untested";
    EXPECT_LE(others_allocating, 2) << preset;
    EXPECT_LE(keyframes_allocating, keyframes / 10) << preset << " of " << keyframes;
  }
}

}  // namespace
