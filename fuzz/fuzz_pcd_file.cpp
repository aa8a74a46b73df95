// Fuzzes the PCD header check that stands before PCL's reader (which crashes on some files
// that are not PCD files): whatever the bytes, a layout or a cfear::Error. A layout it accepts
// must be self-consistent: the check promises binary data of exactly POINTS x point bytes.
#include <cstdint>
#include <fstream>

#include "cfear/error.h"
#include "cfear/io/pcd_file_check.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = cfear::fuzz::writeInputFile(data, size, "map.pcd");
  try {
    const cfear::PcdLayout layout = cfear::checkPcdFile(path, path);
    if (layout.data == "binary" && layout.points * layout.point_bytes > size)
      cfear::fuzz::fail("accepted " + std::to_string(layout.points) + " binary points of " +
                        std::to_string(layout.point_bytes) + " bytes in a file of " +
                        std::to_string(size) + " bytes");
  } catch (const cfear::Error&) {
    // A refused file: expected.
  }
  return 0;
}
