#pragma once
// Sensor facts of the datasets (docs/datasets.md, docs/method.md).
#include <cstdint>

namespace cfear {

constexpr int kOxfordBins = 3768;                   // Navtech CTS350-X
constexpr double kOxfordResolution_m = 0.0438;      // CFEAR's value (the SDK says 0.0432)
constexpr int kBoreasCir304Bins = 3360;             // Navtech CIR304-H
constexpr int kBoreasRas6Bins = 6848;               // Navtech RAS6 (Boreas-RT)
constexpr double kBoreasOldResolution_m = 0.0596;   // CIR304-H before 2021-09-21
constexpr double kBoreasNewResolution_m = 0.04381;  // CIR304-H after, and RAS6
constexpr std::int64_t kBoreasResolutionSwitch_us = 1632182400LL * 1000000;  // 2021-09-21 UTC
constexpr double kBoreasRangeOffset_m = -0.31;  // pyboreas' range correction
constexpr int kMulranBins = 3360;               // Navtech CIR204-H
constexpr int kMulranAzimuths = 400;
constexpr double kMulranResolution_m = 0.0595238;
// RADIATE (Navtech CTS350-X, cropped to 100 m): the SDK's config.yaml radar_calib says
// range_res 0.173611, range_cells 576, azimuth_cells 400, i.e. 576 bins cover 100.0 m.
constexpr int kRadiateBins = 576;
constexpr int kRadiateAzimuths = 400;
constexpr double kRadiateResolution_m = 0.173611;
constexpr double kNominalSweep_s = 0.25;  // 4 Hz spinning radars

}  // namespace cfear
