#pragma once
// The rule that turns a weakly constrained registration into a slide along its weak
// direction (slide_along.h, docs/method.md M16-M18), in one place for the two that apply it:
// the odometry's CfearMatcher and the PCL class PointToDistributionRegistration.
#include <vector>

#include "cfear/features/radar_point.h"
#include "cfear/registration/registration_params.h"
#include "cfear/registration/scan_to_keyframes.h"
#include "cfear/registration/slide_along.h"

namespace cfear {

// The slide's search settings that RegistrationParams carries (the rest keep their defaults).
SlideParams slideParamsOf(const RegistrationParams& params);

// Whether a registration leaves a direction weakly constrained: it stopped as degenerate, or
// converged with the matched normals' spread below slide_max_spread (its estimate along the
// weak direction may have snapped to the grid).
bool isWeak(const RegistrationResult& result, const RegistrationParams& params);

// Slides a weak registration along result.weak_direction on the scan's points (sensor
// frame), from the constrained estimate when it was degenerate; `targets` newest first. When
// a shift is found, result.pose moves along the direction (yaw and the cross-track position
// stay as the surface points fixed them) and result.converged becomes true.
SlideResult slideWeakRegistration(RegistrationResult& result, const RadarPoints& scan_points,
                                  const std::vector<SlideTarget>& targets,
                                  const SlideParams& params, SlideScratch& scratch);

}  // namespace cfear
