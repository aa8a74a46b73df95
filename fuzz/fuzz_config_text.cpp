// Fuzzes the configuration parser (applyConfigText, the format of config.txt and --config)
// and checks its promise that config.txt reads back to the same configuration: whatever
// applyConfigText accepts, configToText writes a text that applyConfigText accepts on a
// default configuration, giving back identical text. The text is compared rather than the
// configuration because configToText prints every number in full (the shortest text that
// reads back as the same double), so equal text means equal values.
#include <cstdint>
#include <string>

#include "cfear/error.h"
#include "cfear/odometry/config_text.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  cfear::OdometryConfig config;
  try {
    cfear::applyConfigText(text, "fuzz.cfg", config);
  } catch (const cfear::Error&) {
    return 0;  // a refused text (unknown key, bad value): expected
  }
  const std::string written = configToText(config);
  cfear::OdometryConfig reread;
  try {
    cfear::applyConfigText(written, "config.txt", reread);
  } catch (const cfear::Error& e) {
    cfear::fuzz::fail(std::string("configToText wrote a text applyConfigText refuses: ") +
                      e.what() + "\n" + written);
  }
  const std::string rewritten = configToText(reread);
  if (rewritten != written)
    cfear::fuzz::fail("config text does not read back to itself:\n" + written + "---\n" +
                      rewritten);
  return 0;
}
