// ROS bags through the tools, as a user of the original CFEAR runs them: cfear_convert --bag makes
// a bag of a dataset folder with the original's topics, cfear_odometry on that bag gives the
// folder's trajectory byte for byte (ROS 1 and ROS 2), --out-bag adds the estimate as a bag, and
// wrong topics or flags are one error line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cfear/datasets/bag_sequence.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

using Result = cfear::test::ToolResult;

std::string fileText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The folder's run and the bag's agree in every trajectory file.
void expectSameRun(const fs::path& folder_run, const fs::path& bag_run,
                   const std::string& boreas_name_folder, const std::string& boreas_name_bag) {
  for (const char* file : {"trajectory_kitti.txt", "trajectory.tum"})
    EXPECT_EQ(fileText(folder_run / file), fileText(bag_run / file)) << file;
  EXPECT_EQ(fileText(folder_run / (boreas_name_folder + ".txt")),
            fileText(bag_run / (boreas_name_bag + ".txt")));
  EXPECT_TRUE(fs::exists(bag_run / "ground_truth_kitti.txt"));
}

TEST(BagTools, ConvertedBagRunsLikeTheFolderInBothFormats) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  cfear::test::TempFolder dir("bagtools");
  const std::string folder = cfear::test::dataPath("oxford_tiny");
  const fs::path folder_run = dir.path / "folder";
  const Result f =
      cfear::test::runTool("cfear_odometry", folder + " --quiet --out " + folder_run.string());
  ASSERT_EQ(f.code, 0) << f.err;
  std::vector<std::string> formats = {".db3"};
  if (cfear::haveRos1Bags())
    formats.push_back(".bag");
  else
    std::cout << "[  SKIPPED ] the ROS 1 case: this build has no ROS 1 bags\n";
  for (const std::string& extension : formats) {
    SCOPED_TRACE(extension);
    const fs::path bag = dir.path / ("tiny" + extension);
    const Result c = cfear::test::runTool("cfear_convert", folder + " --bag " + bag.string());
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_NE(c.out.find("11 oxford scans"), std::string::npos) << c.out;
    const fs::path bag_run = dir.path / ("run" + extension.substr(1));
    const std::string out_bag = "odometry" + extension;
    const Result o =
        cfear::test::runTool("cfear_odometry", bag.string() + " --quiet --out " + bag_run.string() +
                                                   " --out-bag " + out_bag);
    ASSERT_EQ(o.code, 0) << o.err;
    expectSameRun(folder_run, bag_run, "oxford_tiny", "tiny");
    EXPECT_GT(fs::file_size(bag_run / out_bag), 1000u);
    // A bag that exists is not replaced without --force.
    const Result again = cfear::test::runTool("cfear_convert", folder + " --bag " + bag.string());
    EXPECT_NE(again.code, 0);
    EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  }
}

TEST(BagTools, WrongTopicsAndFlagsAreOneLine) {
  CFEAR_REQUIRE_DATA("oxford_tiny");
  cfear::test::TempFolder dir("bagflags");
  const std::string folder = cfear::test::dataPath("oxford_tiny");
  const fs::path bag = dir.path / "tiny.db3";
  ASSERT_EQ(cfear::test::runTool("cfear_convert", folder + " --bag " + bag.string()).code, 0);
  const auto expectOneLine = [](const Result& r, const std::string& says) {
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  // A topic the bag does not have: the bag, the topic and the topics it has.
  const Result missing =
      cfear::test::runTool("cfear_odometry", bag.string() + " --quiet --topic /radar/polar --out " +
                                                 (dir.path / "x").string());
  expectOneLine(missing, "/radar/polar");
  EXPECT_NE(missing.err.find("/Navtech/Polar"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir.path / "x"));
  expectOneLine(cfear::test::runTool("cfear_odometry", folder + " --quiet --topic /a"),
                "--topic is for a ROS bag");
  expectOneLine(cfear::test::runTool("cfear_odometry",
                                     bag.string() + " --quiet --out-bag ../escape.bag --out " +
                                         (dir.path / "y").string()),
                "--out-bag takes a file name");
  expectOneLine(
      cfear::test::runTool("cfear_convert", folder + " --bag " + (dir.path / "tiny.txt").string()),
      "must end in .bag");
  expectOneLine(cfear::test::runTool("cfear_convert",
                                     folder + " --bag " + (dir.path / "z.db3").string() + " --k 3"),
                "--k is for PCD output");
}

}  // namespace
