#pragma once
// One registration seen from above: the keyframes' surface points, the scan's points and
// surface points at the estimate, which of them the registration matched, and which lie on
// moving traffic (known in simulation). The figure of cfear_diagnose, to look at what a
// registration was pulled by.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace cfear::render {

struct MatchFigure {
  std::string title;
  std::vector<Eigen::Vector2d> keyframe_features;        // world frame
  std::vector<Eigen::Vector2d> scan_points;              // the scan's points, world frame
  std::vector<char> scan_points_traffic;                 // by scan point: on a moving vehicle
  std::vector<Eigen::Vector2d> scan_features;            // the scan's surface points, world frame
  std::vector<char> features_matched, features_traffic;  // by surface point
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();      // of the view (the sensor)
  double half_width_m = 60;                              // half of the view's width
};

// Colours (RGB), also what the tests look for in the image.
constexpr unsigned char kStaticRgb[3] = {0, 150, 60};
constexpr unsigned char kTrafficRgb[3] = {220, 30, 30};
constexpr unsigned char kKeyframeRgb[3] = {150, 150, 150};

// Writes the figure as a PNG (atomically); callers hold a cfear::render::EnsureXDisplay.
void renderMatchFigure(const MatchFigure& figure, const std::string& path, int width = 1000,
                       int height = 1000);

}  // namespace cfear::render
