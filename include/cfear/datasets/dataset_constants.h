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
// Boreas' radar follows from the scan's width (RAS6 or CIR304-H) and its resolution from the
// radar and the date of the first azimuth (the CIR304-H changed on 2021-09-21): the rule the
// folder reader and a bag of Boreas scans share.
constexpr const char* boreasSensorName(int bins) {
  return bins == kBoreasRas6Bins ? "RAS6" : "CIR304-H";
}
constexpr double boreasRangeResolution_m(int bins, std::int64_t first_azimuth_us) {
  return bins == kBoreasRas6Bins || first_azimuth_us >= kBoreasResolutionSwitch_us
             ? kBoreasNewResolution_m
             : kBoreasOldResolution_m;
}
constexpr int kMulranBins = 3360;  // Navtech CIR204-H
constexpr int kMulranAzimuths = 400;
constexpr double kMulranResolution_m = 0.0595238;
// RADIATE (Navtech CTS350-X, cropped to 100 m): the SDK's config.yaml radar_calib says
// range_res 0.173611, range_cells 576, azimuth_cells 400, i.e. 576 bins cover 100.0 m.
constexpr int kRadiateBins = 576;
constexpr int kRadiateAzimuths = 400;
constexpr double kRadiateResolution_m = 0.173611;
constexpr double kNominalSweep_s = 0.25;  // 4 Hz spinning radars

}  // namespace cfear
