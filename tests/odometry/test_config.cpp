// The configuration (docs/method.md, "Published configurations"): the presets' published
// values, the text form (one key per member, reading back to the same values), the layering
// preset -> file -> overrides, deprecated keys, and errors that name the file and line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "cfear/error.h"
#include "cfear/odometry/config_text.h"

namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const cfear::Error& e) {
    return e.what();
  }
  return "(no error)";
}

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
}

// Every key is a member's name, and the text reads back to exactly the same configuration.
TEST(OdometryConfig, TextRoundTripIsExact) {
  cfear::OdometryConfig c = cfear::presetConfig("cfear-2", cfear::DatasetKind::kMulran);
  c.registration.regularization = 0.1 + 1e-13;  // needs 17 digits
  c.features.min_eigen_product = 3e-7;
  cfear::OdometryConfig d = cfear::presetConfig("cfear-ctf-s10");
  EXPECT_TRUE(cfear::applyConfigText(cfear::configToText(c), "c.txt", d).empty());
  EXPECT_EQ(cfear::configToText(c), cfear::configToText(d));
  EXPECT_EQ(d.registration.regularization, c.registration.regularization);
  const std::string text = cfear::configToText(c);
  for (const char* key :
       {"grid_resolution_m = 3.5", "min_points_per_cell = 6", "max_outer_iterations = 8",
        "max_inner_iterations = 20", "min_outer_iterations = 2", "max_keyframes = 3", "z_min = 70"})
    EXPECT_NE(text.find(std::string(key) + "\n"), std::string::npos) << key << " in\n" << text;
  EXPECT_EQ(cfear::configKeys().size(), 34u);  // every member of OdometryConfig and its parts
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
            "max_keyframes must be at least 1");
  cfear::ConfigSources sources;
  sources.overrides = "z_min";
  EXPECT_EQ(errorOf([&] { cfear::layeredConfig(sources); }), "--set needs key=value, got 'z_min'");
  sources.overrides.clear();
  sources.config_file = "/nonexistent/my.cfg";
  EXPECT_EQ(errorOf([&] { cfear::layeredConfig(sources); }),
            "/nonexistent/my.cfg: cannot open configuration file");
}

}  // namespace
