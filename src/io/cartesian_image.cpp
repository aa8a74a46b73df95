#include "cfear/io/cartesian_image.h"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cfear/angles.h"
#include "cfear/error.h"
#include "cfear/features/k_strongest.h"
#include "cfear/io/atomic_file.h"

namespace cfear {

void writeCartesianImage(const PolarScan& scan, const std::string& path,
                         const CartesianImageParams& params) {
  const int n = params.size_px;
  const double m_per_px = 2.0 * params.half_width_m / n;
  cv::Mat gray(n, n, CV_8UC1, cv::Scalar(0));
  // Each pixel samples the polar scan at its range and angle (nearest azimuth and bin), so
  // the image shows what the sensor measured without smearing.
  std::vector<double> sorted_angles(scan.azimuth_rad);
  for (int py = 0; py < n; ++py)
    for (int px = 0; px < n; ++px) {
      const double x = (n / 2.0 - py) * m_per_px;  // forward is up
      const double y = (n / 2.0 - px) * m_per_px;  // left is left
      const double r = std::hypot(x, y);
      const int bin =
          static_cast<int>(std::floor((r - scan.range_offset_m) / scan.range_resolution_m));
      if (bin < 0 || bin >= scan.num_bins) continue;
      double theta = std::atan2(y, x);
      if (theta < 0) theta += kTwoPi;
      const int a = static_cast<int>(
                        std::lround(theta / kTwoPi * scan.num_azimuths - 0.5 + scan.num_azimuths -
                                    scan.azimuth_rad[0] / kTwoPi * scan.num_azimuths)) %
                    scan.num_azimuths;
      gray.at<std::uint8_t>(py, px) = scan.row(a)[bin];
    }
  // Stretch the gray levels: radar intensities rarely exceed 140.
  cv::Mat colour;
  gray.convertTo(gray, CV_8UC1, 1.8);
  cv::cvtColor(gray, colour, cv::COLOR_GRAY2BGR);
  if (params.mark_filtered)
    for (const auto& kb : kStrongestBins(scan, {})) {
      const double r = scan.binRange_m(kb.bin), th = scan.azimuth_rad[kb.azimuth];
      const int px = static_cast<int>(n / 2.0 - r * std::sin(th) / m_per_px);
      const int py = static_cast<int>(n / 2.0 - r * std::cos(th) / m_per_px);
      if (px >= 0 && py >= 0 && px < n && py < n)
        colour.at<cv::Vec3b>(py, px) = cv::Vec3b(40, 40, 255);
    }
  if (params.features)
    for (const auto& f : *params.features) {
      auto toPixel = [&](const Eigen::Vector2d& q) {
        return cv::Point(static_cast<int>(n / 2.0 - q.y() / m_per_px),
                         static_cast<int>(n / 2.0 - q.x() / m_per_px));
      };
      cv::line(colour, toPixel(f.mean), toPixel(f.mean + 2.0 * f.normal), {80, 255, 80}, 1,
               cv::LINE_AA);
      cv::circle(colour, toPixel(f.mean), 3, {60, 220, 60}, cv::FILLED, cv::LINE_AA);
    }
  cv::putText(colour, scan.sensor + "  " + scan.name, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6,
              {255, 255, 255}, 1);
  cv::putText(colour, std::to_string(static_cast<int>(params.half_width_m)) + " m",
              {n - 70, n - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1);
  AtomicFile file(path);
  if (!cv::imwrite(file.tempPath(), colour, {cv::IMWRITE_JPEG_QUALITY, 88}))
    throw Error(path, "cannot write image");
  file.commit();
}

}  // namespace cfear
