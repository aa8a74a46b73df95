#include "cfear/registration/registration_params.h"

#include "cfear/error.h"

namespace cfear {

std::string costTypeName(CostType c) {
  switch (c) {
    case CostType::kP2P:
      return "p2p";
    case CostType::kP2L:
      return "p2l";
    case CostType::kP2D:
      return "p2d";
  }
  return "p2d";
}

std::string lossTypeName(LossType l) {
  switch (l) {
    case LossType::kNone:
      return "none";
    case LossType::kHuber:
      return "huber";
    case LossType::kCauchy:
      return "cauchy";
  }
  return "none";
}

std::string stopReasonName(StopReason r) {
  switch (r) {
    case StopReason::kNotRun:
      return "not run";
    case StopReason::kConverged:
      return "converged";
    case StopReason::kIterationLimit:
      return "iteration limit";
    case StopReason::kTooFewCorrespondences:
      return "too few correspondences";
    case StopReason::kDegenerate:
      return "degenerate geometry";
    case StopReason::kInvalidInput:
      return "invalid input";
  }
  return "not run";
}

CostType costTypeFromName(const std::string& name) {
  for (const CostType c : {CostType::kP2P, CostType::kP2L, CostType::kP2D})
    if (costTypeName(c) == name) return c;
  throw Error("", "unknown cost '" + name + "' (expected p2p, p2l or p2d)");
}

StopReason stopReasonFromName(const std::string& name) {
  for (const StopReason r :
       {StopReason::kNotRun, StopReason::kConverged, StopReason::kIterationLimit,
        StopReason::kTooFewCorrespondences, StopReason::kDegenerate, StopReason::kInvalidInput})
    if (stopReasonName(r) == name) return r;
  throw Error("", "unknown stop reason '" + name + "'");
}

LossType lossTypeFromName(const std::string& name) {
  for (const LossType l : {LossType::kNone, LossType::kHuber, LossType::kCauchy})
    if (lossTypeName(l) == name) return l;
  throw Error("", "unknown loss '" + name + "' (expected none, huber or cauchy)");
}

}  // namespace cfear
