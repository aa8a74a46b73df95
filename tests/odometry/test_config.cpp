// The configuration (docs/method.md, "Published configurations"): the presets' published
// values, the text form (one key per member, reading back to the same values), the layering
// preset -> file -> overrides, deprecated keys, and errors that name the file and line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "cfear/error.h"
#include "cfear/io/config_file.h"
#include "cfear/odometry/config_text.h"
#include "cfear/odometry/radar_odometry.h"
#include "test_data.h"

namespace {

using cfear::test::errorOf;

TEST(OdometryConfig, PresetsHaveThePublishedValues) {
  const auto c2 = cfear::presetConfig("cfear-2", cfear::DatasetKind::kMulran);
  EXPECT_EQ(c2.filter.z_min, 70);
  EXPECT_EQ(c2.max_keyframes, 3);
  EXPECT_EQ(c2.registration.cost, cfear::CostType::kP2L);
  EXPECT_EQ(c2.features.grid_resolution_m, 3.5);
  EXPECT_FALSE(c2.features.intensity_weighting);
  const auto c3 = cfear::presetConfig("cfear-3");
  EXPECT_EQ(c3.filter.k, 40);
  EXPECT_EQ(c3.registration.cost, cfear::CostType::kP2P);
  const auto s10 = cfear::presetConfig("cfear-ctf-s10", cfear::DatasetKind::kBoreas);
  EXPECT_EQ(s10.max_keyframes, 10);
  EXPECT_TRUE(s10.registration.coarse_to_fine);
  EXPECT_EQ(s10.registration.regularization, 1.0);
  EXPECT_EQ(cfear::presetConfig("cfear-ctf-s10").registration.regularization, 0.1);
  EXPECT_THROW(cfear::presetConfig("cfear-9"), cfear::Error);
  // RADIATE records with Oxford's sensor (CTS350-X): every preset takes Oxford's values.
  for (const auto& name : cfear::presetNames())
    EXPECT_EQ(cfear::configToText(cfear::presetConfig(name, cfear::DatasetKind::kRadiate)),
              cfear::configToText(cfear::presetConfig(name, cfear::DatasetKind::kOxford)))
        << name;
}

// Every key is a member's name, and the text reads back to exactly the same configuration.
TEST(OdometryConfig, TextRoundTripIsExact) {
  cfear::OdometryConfig c = cfear::presetConfig("cfear-2", cfear::DatasetKind::kMulran);
  c.registration.regularization = 0.1 + 1e-13;  // needs 17 digits
  c.features.min_eigen_product = 3e-7;
  c.registration.slide_along_points = true;
  c.registration.slide_min_prominence = 0.15;
  cfear::OdometryConfig d = cfear::presetConfig("cfear-ctf-s10");
  EXPECT_TRUE(cfear::applyConfigText(cfear::configToText(c), "c.txt", d).empty());
  EXPECT_EQ(cfear::configToText(c), cfear::configToText(d));
  EXPECT_EQ(d.registration.regularization, c.registration.regularization);
  const std::string text = cfear::configToText(c);
  for (const char* key :
       {"grid_resolution_m = 3.5", "min_points_per_cell = 6", "max_outer_iterations = 8",
        "max_inner_iterations = 20", "min_outer_iterations = 2", "max_keyframes = 3", "z_min = 70",
        "slide_along_points = true", "slide_min_prominence = 0.15"})
    EXPECT_NE(text.find(std::string(key) + "\n"), std::string::npos) << key << " in\n" << text;
  EXPECT_EQ(cfear::configKeys().size(), 42u);  // every member of OdometryConfig and its parts
}

// Layers apply in order and each changes only the keys it names; a deprecated key still
// works and says so.
TEST(OdometryConfig, PresetThenFileThenOverrides) {
  const std::string file = ::testing::TempDir() + "cfear_layers_" + std::to_string(::getpid());
  {
    std::ofstream out(file);
    out << "# a comment\nz_min = 65\nkeyframes = 6\nloss = cauchy   # trailing comment\n";
  }
  cfear::ConfigSources sources;
  sources.preset = "cfear-3-p2d";
  sources.dataset = cfear::DatasetKind::kBoreas;
  sources.config_file = file;
  sources.overrides = "z_min=70,k=20";
  std::vector<std::string> notices;
  const cfear::OdometryConfig c = cfear::layeredConfig(sources, &notices);
  std::remove(file.c_str());
  EXPECT_EQ(c.filter.z_min, 70);  // the override wins over the file
  EXPECT_EQ(c.filter.k, 20);      // the override
  EXPECT_EQ(c.max_keyframes, 6);  // the file, through the deprecated key
  EXPECT_EQ(c.registration.loss, cfear::LossType::kCauchy);
  EXPECT_EQ(c.registration.regularization, 1.0);  // the preset for Boreas
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0], file + ":3: warning: 'keyframes' is deprecated, use 'max_keyframes'");
}

TEST(OdometryConfig, ErrorsNameTheSourceAndLine) {
  cfear::OdometryConfig d = cfear::presetConfig("cfear-ctf-s10");
  EXPECT_EQ(errorOf([&] { cfear::applyConfigText("k = 12\nbogus = 3\n", "run.cfg", d); }),
            "run.cfg:2: unknown parameter 'bogus'");
  EXPECT_EQ(errorOf([&] { cfear::applyConfigText("k 12\n", "run.cfg", d); }),
            "run.cfg:1: expected 'key = value'");
  EXPECT_EQ(errorOf([&] { cfear::setConfigValue(d, "z_min", "abc"); }),
            "z_min needs a number, got 'abc'");
  EXPECT_EQ(errorOf([&] { cfear::setConfigValue(d, "max_keyframes", "0"); }),
            "max_keyframes must be >= 1 and <= 1000 (got 0)");
  cfear::ConfigSources sources;
  sources.overrides = "z_min";
  EXPECT_EQ(errorOf([&] { cfear::layeredConfig(sources); }), "--set needs key=value, got 'z_min'");
  sources.overrides.clear();
  sources.config_file = "/nonexistent/my.cfg";
  EXPECT_EQ(errorOf([&] { cfear::layeredConfig(sources); }),
            "/nonexistent/my.cfg: cannot open configuration file (no such file)");
}

}  // namespace

// Values that used to be accepted and then failed deep inside (PCL warnings, an empty
// results folder) or ran silently degraded: each is refused when the configuration is built,
// naming the key and the allowed range.
TEST(OdometryConfig, EveryParameterIsCheckedAgainstItsRange) {
  const std::pair<const char*, const char*> bad[] = {
      {"z_min=300", "z_min must be >= 0 and <= 255 (got 300)"},
      {"loss_scale=0", "loss_scale must be > 0 and <= 100 (got 0)"},
      {"loss_scale=-1", "loss_scale must be > 0 and <= 100 (got -1)"},
      {"regularization=-5", "regularization must be >= 0 and <= 1000000 (got -5)"},
      {"radius_m=-1", "radius_m must be > 0 and <= 100 (got -1)"},
      {"max_outer_iterations=0", "max_outer_iterations must be >= 1 and <= 1000 (got 0)"},
      {"max_speed_mps=0", "max_speed_mps must be > 0 and <= 1000 (got 0)"},
      {"keyframe_distance_m=-1", "keyframe_distance_m must be >= 0 and <= 1000 (got -1)"},
      {"grid_resolution_m=1e-9", "grid_resolution_m must be >= 0.05 and <= 100 (got 1e-09)"},
      {"k=1000000000", "k must be >= 1 and <= 4096 (got 1000000000)"},
      {"max_outer_iterations=2,min_outer_iterations=3",
       "min_outer_iterations (3) must not exceed max_outer_iterations (2)"},
      {"preset=cfear-1",
       "preset cannot be set as one value; choose it with --preset (or as the "
       "first line of a configuration file)"},
  };
  for (const auto& [overrides, message] : bad) {
    cfear::ConfigSources sources;
    sources.overrides = overrides;
    EXPECT_EQ(errorOf([&] { cfear::layeredConfig(sources); }), message) << overrides;
  }
  // The library checks too: a configuration built in code is refused by the odometry.
  cfear::OdometryConfig config;
  config.registration.loss_scale = 0;
  EXPECT_EQ(errorOf([&] { cfear::RadarOdometry odometry(config); }),
            "loss_scale must be > 0 and <= 100 (got 0)");
  // Every preset, on every dataset, is inside the ranges.
  for (const auto& name : cfear::presetNames())
    for (auto dataset : {cfear::DatasetKind::kOxford, cfear::DatasetKind::kBoreas,
                         cfear::DatasetKind::kMulran, cfear::DatasetKind::kRadiate})
      EXPECT_NO_THROW(cfear::validateConfig(cfear::presetConfig(name, dataset))) << name;
}

// "preset = NAME" in a file applies that preset (every value), then the lines after it
// override; anywhere else it is refused rather than only relabelling the output.
TEST(OdometryConfig, PresetInAFileAppliesThePreset) {
  cfear::OdometryConfig c = cfear::presetConfig("cfear-ctf-s10");
  cfear::applyConfigText("preset = cfear-1\nz_min = 65\n", "a.cfg", c, cfear::DatasetKind::kMulran);
  cfear::OdometryConfig expected = cfear::presetConfig("cfear-1", cfear::DatasetKind::kMulran);
  expected.filter.z_min = 65;
  EXPECT_EQ(cfear::configToText(c), cfear::configToText(expected));
  EXPECT_EQ(c.max_keyframes, 1);
  EXPECT_EQ(errorOf([&] { cfear::applyConfigText("k = 12\npreset = cfear-1\n", "b.cfg", c); }),
            "b.cfg:2: preset must come before every other key");
  EXPECT_EQ(
      errorOf([&] { cfear::applyConfigText("preset = cfear-9\n", "c.cfg", c); }).substr(0, 33),
      "c.cfg:1: unknown preset 'cfear-9'");
}
