// Expressing a track in an output representation without changing what plays.
#pragma once

#include "rotkey/refine.hpp"
#include "rotkey/track.hpp"

namespace rotkey {

// Where the track is going: the JSON keyframe format can say every interpolation rotkey knows;
// glTF only STEP, LINEAR (short-path slerp) and CUBICSPLINE, always on quaternions.
enum class OutputKind { kKeyframes, kGltf };

struct ExpressedTrack {
  Track track;
  bool keys_inserted = false;     // the interpolation could not be carried; slerp keys added
  int inserted = 0;               // how many
  double max_error_rad = 0;       // of the inserted-key approximation, at its check points
  int sign_flips_fixed = 0;       // quaternion keys negated to make signs continuous
  double min_gimbal_distance_rad = 0;  // of Euler-like output keys; +inf otherwise
};

// The same motion in `format` (forced to quaternion for kGltf). Interpolations that do not
// depend on the representation (step, slerp, nlerp, Bézier, squad) carry over exactly;
// `linear` carries over only into the same representation (per-angle linear Euler stays
// per-angle linear in the same order); CUBICSPLINE only into quaternions; Euler curves only
// into JSON keyframes in their own convention. Otherwise keys are
// inserted until slerp is within tolerance_rad of the input (refineToSlerp). Output
// parameters are continuous over time (parametersFromQuat with the previous key); keys in the
// input's own format are kept as written. Non-rotation tracks are returned unchanged.
ExpressedTrack expressTrack(const Track& input, const RotationFormat& format, OutputKind kind,
                            double tolerance_rad);

}  // namespace rotkey
