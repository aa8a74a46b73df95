#include "cfear/registration/registration_params.h"

#include "cfear/enum_names.h"
#include "cfear/error.h"

namespace cfear {

namespace {

constexpr EnumNames<CostType, 3> kCostNames{
    {{CostType::kP2P, "p2p"}, {CostType::kP2L, "p2l"}, {CostType::kP2D, "p2d"}}};
constexpr EnumNames<LossType, 3> kLossNames{
    {{LossType::kNone, "none"}, {LossType::kHuber, "huber"}, {LossType::kCauchy, "cauchy"}}};
constexpr EnumNames<StopReason, 6> kStopReasonNames{
    {{StopReason::kNotRun, "not run"},
     {StopReason::kConverged, "converged"},
     {StopReason::kIterationLimit, "iteration limit"},
     {StopReason::kTooFewCorrespondences, "too few correspondences"},
     {StopReason::kDegenerate, "degenerate geometry"},
     {StopReason::kInvalidInput, "invalid input"}}};

}  // namespace

std::string costTypeName(CostType c) { return nameOf(c, kCostNames, "p2d"); }
std::string lossTypeName(LossType l) { return nameOf(l, kLossNames, "none"); }
std::string stopReasonName(StopReason r) { return nameOf(r, kStopReasonNames, "not run"); }

CostType costTypeFromName(const std::string& name) {
  if (const auto c = valueNamed(name, kCostNames)) return *c;
  throw Error("", "unknown cost '" + name + "' (expected " + nameList(kCostNames) + ")");
}

StopReason stopReasonFromName(const std::string& name) {
  if (const auto r = valueNamed(name, kStopReasonNames)) return *r;
  throw Error("", "unknown stop reason '" + name + "'");
}

LossType lossTypeFromName(const std::string& name) {
  if (const auto l = valueNamed(name, kLossNames)) return *l;
  throw Error("", "unknown loss '" + name + "' (expected " + nameList(kLossNames) + ")");
}

}  // namespace cfear
