#pragma once
// The robust losses L of the 2024 paper's eq. (1) (docs/method.md, eq. M7), on the squared
// residual s: Huber(a) = s if s <= a^2, else 2 a sqrt(s) - a^2; Cauchy(c) = c^2 log(1 + s/c^2).
// weight() is dL/ds, the iteratively reweighted least-squares weight of a residual.
#include <cmath>

#include "cfear/registration/registration_params.h"

namespace cfear {

struct RobustLoss {
  LossType type = LossType::kNone;
  double scale = 0.1;  // a or c

  double rho(double s) const {
    const double a2 = scale * scale;
    switch (type) {
      case LossType::kHuber:
        return s <= a2 ? s : 2.0 * scale * std::sqrt(s) - a2;
      case LossType::kCauchy:
        return a2 * std::log1p(s / a2);
      case LossType::kNone:
        break;
    }
    return s;
  }
  double weight(double s) const {
    const double a2 = scale * scale;
    switch (type) {
      case LossType::kHuber:
        return s <= a2 ? 1.0 : scale / std::sqrt(s);
      case LossType::kCauchy:
        return 1.0 / (1.0 + s / a2);
      case LossType::kNone:
        break;
    }
    return 1.0;
  }
};

}  // namespace cfear
