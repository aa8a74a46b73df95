#pragma once
// Writes a simulated drive in its sensor's dataset layout, so the dataset readers read it
// back like a real recording:
//   Oxford : radar/<first azimuth us>.png, radar.timestamps, gt/radar_odometry.csv
//   Boreas : radar/<azimuth 199 us>.png, applanix/radar_poses.csv (z-up radar, heading = -yaw
//            in pyboreas' convention, poses at the file stamps)
//   MulRan : sensor_data/radar/polar/<last azimuth ns>.png, global_pose.csv (poses at
//            mid-sweep)
#include <functional>
#include <string>

#include "cfear/sim/simulated_sequence.h"

namespace cfear::sim {

void writeSimulatedSequence(const SimulatedSequence& sequence, const std::string& folder,
                            const std::function<void(std::size_t)>& on_scan_written = {});

}  // namespace cfear::sim
