// Fuzzes the reader of scans.csv, the per-scan record of a run: a header naming the columns
// (in any order, extra columns allowed), then rows read by column name.
#include <cstdint>

#include "cfear/error.h"
#include "cfear/io/scan_report_csv.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = cfear::fuzz::writeInputFile(data, size, "scans.csv");
  try {
    cfear::readScanReports(path);
  } catch (const cfear::Error&) {
    // A refused file: expected.
  }
  return 0;
}
