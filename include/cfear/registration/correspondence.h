#pragma once
// A matched pair of the registration (association.h makes them): what the iteration callback
// of registerToKeyframes and the PCL class's visualisation see.

namespace cfear {

/// One association: a source surface point matched to a keyframe's surface point.
struct Correspondence {
  int source;    ///< index into the source's surface points
  int keyframe;  ///< index into the keyframes registered against
  int target;    ///< index into that keyframe's surface points
};

}  // namespace cfear
