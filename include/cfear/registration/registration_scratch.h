#pragma once
// The buffers of registerToKeyframes (scan_to_keyframes.h), kept by a caller that registers
// scan after scan (CfearMatcher) so that the per-scan loop allocates nothing once warm. An
// internal: it holds the association's own types, and is not installed.
#include <vector>

#include "cfear/registration/association.h"
#include "cfear/registration/keyframe_view.h"

namespace cfear {

struct RegistrationScratch {
  Association association;
  AssociationMemory memory;  // what the outer iterations' associations share
  std::vector<const std::vector<TargetFeature>*> targets;  // per keyframe, cached or computed
  std::vector<std::vector<TargetFeature>> computed;        // for keyframes without a cache
};

}  // namespace cfear
