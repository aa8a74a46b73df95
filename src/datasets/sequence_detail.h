#pragma once
// Shared by the dataset readers: listing timestamp-named scan files, reading polar PNGs stored
// range x azimuth.
#include <string>
#include <vector>

#include "cfear/datasets/scan_sequence.h"

namespace cfear::detail {

// Files "<digits><extension>" in `folder`, sorted by their numeric stamp. `stamp_digits_per_us`
// scales the stamp to microseconds (1 for us stamps, 1000 for ns). Files with other names are
// ignored; throws cfear::Error if the folder cannot be read.
std::vector<ScanEntry> listStampedFiles(const std::string& folder, const std::string& extension,
                                        std::int64_t stamp_units_per_us);
bool isDirectory(const std::string& path);
// Throws cfear::Error naming `path` if it exists but is not a regular file.
bool isFile(const std::string& path);

// A polar PNG stored range x azimuth (MulRan, RADIATE: `bins` rows, `azimuths` columns, no
// metadata), transposed into one row per azimuth: num_azimuths, num_bins and intensity are
// set, the rest is the caller's. Throws cfear::Error naming the file for another size, said
// as "<dataset> polar scans are B range rows x A azimuth columns".
PolarScan readRangeByAzimuthPng(const std::string& path, int bins, int azimuths,
                                const std::string& dataset);

}  // namespace cfear::detail
