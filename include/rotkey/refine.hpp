// Turning any rotation curve into keys that glTF's LINEAR (short-path slerp) plays within a
// tolerance of it: what convert does when the output cannot express the input's interpolation
// (Euler keys interpolated per angle, Bézier, squad), and what keeps slerp segments under 180°.
#pragma once

#include <vector>

#include "rotkey/playback.hpp"

namespace rotkey {

// Samples per segment at which the slerp chord is compared with the curve. Between samples
// the error of a smooth curve differs from its sampled value by O((h/16)²·curvature), far
// below the tolerance once the segment is fine enough to pass at 16 points.
constexpr int kRefineSamplesPerSegment = 16;
// No key is inserted closer than this to a neighbour (float32 times near 100 s are 8e-6 s
// apart, so closer keys could not even be stored as distinct glTF times).
constexpr double kMinKeyIntervalSeconds = 1e-4;
// A slerp segment whose ends are this close to 180° apart is split: at 180° the short path is
// ambiguous and players disagree about the direction.
constexpr double kMaxSlerpSegmentRad = kPi * (179.0 / 180.0);

struct SlerpKeys {
  std::vector<double> times;
  std::vector<Quat> rotations;  // sign-continuous
  double max_error_rad = 0;     // largest error seen at the check points
  int keys_inserted = 0;
};

// Keys at every original key time plus midpoints inserted (recursively) until the slerp
// between neighbours is within tolerance_rad of the curve at every check point. Precondition:
// tolerance_rad > 0.
SlerpKeys refineToSlerp(CurveSampler& curve, double tolerance_rad);

// True when playing the track's keys with slerp reproduces the track exactly: its
// interpolation is step or slerp, or linear in a quaternion or matrix representation.
bool slerpReproduces(const Track& track);

}  // namespace rotkey
