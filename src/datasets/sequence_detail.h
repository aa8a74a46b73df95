#pragma once
// Shared by the dataset readers: listing timestamp-named scan files.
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
bool isFile(const std::string& path);

}  // namespace cfear::detail
