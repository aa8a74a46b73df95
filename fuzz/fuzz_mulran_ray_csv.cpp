// Fuzzes the MulRan "ray" CSV reader: 400 lines of "t_ns, angle_deg, encoder, counter, 3360
// intensities", parsed field by field with strtoll/strtod/strtol. A whole scan is about 3 MB,
// so the real file is a seed for the checks after the last line (line count, azimuth times,
// validatePolarScan), and short synthetic files for the per-line parsing.
#include <cstdint>

#include "cfear/datasets/scan_files.h"
#include "cfear/error.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = cfear::fuzz::writeInputFile(data, size, "1564718976161407002.csv");
  try {
    cfear::readMulranRayCsv(path);
  } catch (const cfear::Error&) {
    // A refused file: expected.
  }
  return 0;
}
