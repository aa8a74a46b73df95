// The scan PNG decoder: the same bytes as OpenCV's libpng decoder on every real scan, every
// row filter undone, and hostile files refused by their header, before any pixel is inflated.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <opencv2/imgcodecs.hpp>

#include "cfear/datasets/dataset_constants.h"
#include "cfear/datasets/scan_files.h"
#include "cfear/error.h"
#include "png_builder.h"
#include "test_data.h"

namespace fs = std::filesystem;
using cfear::test::dataPath;

namespace {

using cfear::test::errorOf;

// Every pixel of the decoded scan against libpng's decoding of the same file.
void expectSameAsOpenCv(const cfear::PolarScan& scan, const std::string& path) {
  const cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(image.type(), CV_8UC1) << path;
  ASSERT_EQ(image.rows, scan.num_azimuths) << path;
  ASSERT_EQ(image.cols, scan.num_bins + 11) << path;
  for (int a = 0; a < image.rows; ++a) {
    const std::uint8_t* px = image.ptr<std::uint8_t>(a);
    std::uint64_t stamp = 0;
    for (int i = 7; i >= 0; --i) stamp = (stamp << 8) | px[i];
    ASSERT_EQ(scan.azimuth_time_us[a], static_cast<std::int64_t>(stamp)) << path << " row " << a;
    ASSERT_EQ(0, std::memcmp(scan.row(a), px + 11, scan.num_bins)) << path << " row " << a;
  }
}

}  // namespace

TEST(PngDecoder, EveryRealScanDecodesToLibpngsBytes) {
  CFEAR_REQUIRE_DATA("oxford_tiny/radar");
  int decoded = 0;
  for (const char* folder : {"oxford_tiny/radar", "oxford_extra_frames"}) {
    if (!cfear::test::haveData(folder)) continue;
    for (const auto& f : fs::recursive_directory_iterator(dataPath(folder)))
      if (f.path().extension() == ".png") {
        expectSameAsOpenCv(cfear::decodeOxfordScan(f.path().string()), f.path().string());
        ++decoded;
      }
  }
  if (cfear::test::haveData("boreas_rt_frame/test_frame.png")) {
    const std::string path = dataPath("boreas_rt_frame/test_frame.png");
    expectSameAsOpenCv(cfear::decodeBoreasScan(path), path);
    ++decoded;
  }
  EXPECT_GE(decoded, 12);  // the 11 Oxford scans of oxford_tiny and the Boreas-RT frame
}

TEST(PngDecoder, UndoesEveryRowFilter) {
  cfear::test::TempFolder dir("png_filters");
  cfear::test::PngSpec spec;
  spec.width = cfear::kOxfordBins + 11;
  spec.height = 10;
  spec.pixels = cfear::test::navtechPixels(10, cfear::kOxfordBins, 1547131046353776, 625);
  for (int filter : {0, 1, 2, 3, 4, -1}) {
    spec.filter = filter;
    const std::string path = (dir.path / ("f" + std::to_string(filter + 1) + ".png")).string();
    cfear::test::writePng(path, spec);
    expectSameAsOpenCv(cfear::decodeOxfordScan(path), path);
  }
}

// The Paeth predictor's ties, which the smooth synthetic rows above never make: where the
// up and up-left predictions are equally near (left 110, up 80, up-left 100: p = 90, both 10
// away, left 20), the standard takes up. A decoder taking up-left passes every other test.
TEST(PngDecoder, PaethTiesGoToUpThenUpLeft) {
  cfear::test::TempFolder dir("png_paeth");
  cfear::test::PngSpec spec;
  spec.width = cfear::kOxfordBins + 11;
  spec.height = 4;
  spec.pixels = cfear::test::navtechPixels(4, cfear::kOxfordBins, 1547131046353776, 625);
  for (int x = 20; x + 1 < static_cast<int>(spec.width); x += 7) {
    const auto at = [&](int row, int column) -> std::uint8_t& {
      return spec.pixels[static_cast<std::size_t>(row) * spec.width + column];
    };
    at(2, x) = 100, at(2, x + 1) = 80;  // up-left and up
    at(3, x) = 110;                     // left of the predicted byte at (3, x + 1)
    at(3, x + 1) = static_cast<std::uint8_t>(x);
  }
  spec.filter = 4;
  const std::string path = (dir.path / "paeth.png").string();
  cfear::test::writePng(path, spec);
  expectSameAsOpenCv(cfear::decodeOxfordScan(path), path);
}

// Scans keep their image data in one IDAT chunk; other writers split it (libpng every 8 KB):
// the chunks are joined before inflating, and the image is the same.
TEST(PngDecoder, ImageDataSplitOverSeveralChunks) {
  cfear::test::TempFolder dir("png_chunks");
  cfear::test::PngSpec spec;
  spec.width = cfear::kOxfordBins + 11;
  spec.height = 10;
  spec.pixels = cfear::test::navtechPixels(10, cfear::kOxfordBins, 1547131046353776, 625);
  for (int chunks : {2, 7}) {
    spec.idat_chunks = chunks;
    const std::string path = (dir.path / ("c" + std::to_string(chunks) + ".png")).string();
    cfear::test::writePng(path, spec);
    expectSameAsOpenCv(cfear::decodeOxfordScan(path), path);
  }
}

TEST(PngDecoder, HostileHeadersAreRefusedBeforeInflating) {
  cfear::test::TempFolder dir("png_hostile");
  const std::string path = (dir.path / "1547131046353776.png").string();
  cfear::test::PngSpec spec;
  spec.width = cfear::kOxfordBins + 11;
  spec.pixels = cfear::test::navtechPixels(4, cfear::kOxfordBins, 1547131046353776, 625);
  // 3779 x 250000 would inflate to 945 MB; the header alone decides.
  spec.height = 250000;
  cfear::test::writePng(path, spec);
  EXPECT_EQ(errorOf([&] { cfear::decodeOxfordScan(path); }),
            path + ": image has 250000 azimuth rows (expected 2 to 5600)");
  spec.height = 0xffffffffu;  // over 2^30 pixels: OpenCV's limit used to throw its own text
  cfear::test::writePng(path, spec);
  EXPECT_EQ(errorOf([&] { cfear::decodeOxfordScan(path); }),
            path + ": image has 4294967295 azimuth rows (expected 2 to 5600)");
  spec.height = 4;
  spec.width = 100;
  cfear::test::writePng(path, spec);
  EXPECT_NE(errorOf([&] {
              cfear::decodeOxfordScan(path);
            }).find(path + ": image is 100 pixels wide (89 range bins); expected 3768 bins"),
            std::string::npos);
  spec.width = spec.height = 30000;  // RGBA16: OpenCV allocated 7.2 GB for this 70-byte file
  spec.bit_depth = 16;
  spec.color_type = 6;
  spec.pixels.clear();
  cfear::test::writePng(path, spec);
  EXPECT_EQ(errorOf([&] { cfear::decodeOxfordScan(path); }),
            path + ": expected an 8-bit greyscale PNG, found bit depth 16, colour type 6");
  spec.color_type = 0;
  spec.height = 4;
  spec.pixels = cfear::test::navtechPixels(4, cfear::kOxfordBins, 1547131046353776, 625);
  spec.width = cfear::kOxfordBins + 11;
  cfear::test::writePng(path, spec);
  EXPECT_EQ(errorOf([&] { cfear::decodeOxfordScan(path); }),
            path + ": expected an 8-bit greyscale PNG, found bit depth 16, colour type 0");
}

TEST(PngDecoder, ImageDataOfTheWrongLengthIsOneError) {
  cfear::test::TempFolder dir("png_length");
  const std::string path = (dir.path / "1547131046353776.png").string();
  cfear::test::PngSpec spec;
  spec.width = cfear::kOxfordBins + 11;
  spec.height = 400;  // the header says 400 rows, the data holds 399
  spec.pixels = cfear::test::navtechPixels(399, cfear::kOxfordBins, 1547131046353776, 625);
  cfear::test::writePng(path, spec);
  EXPECT_EQ(errorOf([&] { cfear::decodeOxfordScan(path); }),
            path + ": not a readable PNG image (image data too short: 1508220 of 1512000 bytes)");
  spec.pixels = cfear::test::navtechPixels(400, cfear::kOxfordBins, 1547131046353776, 625);
  spec.extra_bytes = 10;
  cfear::test::writePng(path, spec);
  EXPECT_EQ(errorOf([&] { cfear::decodeOxfordScan(path); }),
            path + ": not a readable PNG image (more image data than the header's size)");
  spec.extra_bytes = 0;
  spec.bad_filter_row = 7;
  cfear::test::writePng(path, spec);
  EXPECT_EQ(errorOf([&] { cfear::decodeOxfordScan(path); }),
            path + ": not a readable PNG image (row 7 has filter type 9)");
}
