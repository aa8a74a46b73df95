// What every tool does alike: --version prints the tool's name and the library version (the
// generated cfear/version.h), --help and -h print the usage and exit 0, an unknown option is
// one error line naming it.
#include <gtest/gtest.h>

#include <algorithm>

#include "cfear/version.h"
#include "test_data.h"

namespace {

const char* const kTools[] = {
    "cfear_convert",  "cfear_simulate", "cfear_realism", "cfear_eval",
    "cfear_odometry", "cfear_compare",  "cfear_study",   "cfear_diagnose",
#ifdef CFEAR_WITH_RENDER
    "cfear_render",
#endif
#ifdef CFEAR_WITH_ROS_NODE  // answers without a rosmaster: it reads its flags first
    "cfear_ros_node",
#endif
};

TEST(ToolConventions, VersionHelpAndUnknownOptions) {
  for (const char* tool : kTools) {
    const auto version = cfear::test::runTool(tool, "--version");
    EXPECT_EQ(version.code, 0) << tool;
    EXPECT_EQ(version.out, std::string(tool) + " " + cfear::versionString() + "\n") << tool;
    EXPECT_EQ(std::string(CFEAR_VERSION_STRING).rfind("0.", 0), 0u);
    for (const char* help : {"--help", "-h"}) {
      const auto usage = cfear::test::runTool(tool, help);
      EXPECT_EQ(usage.code, 0) << tool << " " << help;
      EXPECT_EQ(usage.out.rfind("usage: " + std::string(tool), 0), 0u) << tool << ": " << usage.out;
    }
    const auto bad = cfear::test::runTool(tool, "--no-such-option");
    EXPECT_EQ(bad.code, 1) << tool;
    EXPECT_EQ(bad.err,
              std::string(tool) + ": error: unknown option '--no-such-option' (see --help)\n")
        << tool;
  }
}

}  // namespace
