#pragma once
// Angles: pi and the degree conversions, written once. Each conversion multiplies first and
// divides second (deg * pi / 180), the order every caller used before, so results are the same
// to the last bit.
namespace cfear {

inline constexpr double kPi = 3.14159265358979323846;  // kPi, without relying on _USE_MATH_DEFINES
inline constexpr double kTwoPi = 2 * kPi;

constexpr double radiansFromDegrees(double degrees) { return degrees * kPi / 180.0; }
constexpr double degreesFromRadians(double radians) { return radians * 180.0 / kPi; }

}  // namespace cfear
