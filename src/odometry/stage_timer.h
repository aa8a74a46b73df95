#pragma once
// The wall time of one step of the pipeline, written into its ScanReport field when the step's
// scope ends, so the steps read as steps rather than as clock calls.
#include <chrono>

namespace cfear::detail {

class StageTimer {
 public:
  explicit StageTimer(double& elapsed_ms) : elapsed_ms_(elapsed_ms), start_(Clock::now()) {}
  ~StageTimer() {
    elapsed_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  double& elapsed_ms_;
  Clock::time_point start_;
};

}  // namespace cfear::detail
