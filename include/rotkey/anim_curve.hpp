// Animation curves keyed per component, as FBX and the animation packages that write it key
// them: each Euler angle (or coordinate) has keys of its own, and each key says how the curve
// goes on to the next one.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "rotkey/euler.hpp"
#include "rotkey/quat.hpp"

namespace rotkey {

// How a key's curve reaches the next key (FBX's interpolation, ufbx's names).
enum class CurveSegment {
  kConstant,      // hold this key's value until the next key
  kConstantNext,  // hold the next key's value from just after this key
  kLinear,
  kCubic,         // a cubic Bézier in (time, value), see CurveKey
};

// kCubic: the curve from key a to key b is the Bézier through (a.time, a.value),
// (a.time + a.right_dx, a.value + a.right_dy), (b.time - b.left_dx, b.value - b.left_dy) and
// (b.time, b.value), solved for its parameter at each time. With dx a third of the interval
// (FBX's unweighted tangents) that is the cubic Hermite with slopes dy/dx.
struct CurveKey {
  double time = 0;  // seconds
  double value = 0;
  CurveSegment to_next = CurveSegment::kLinear;
  double right_dx = 0, right_dy = 0, left_dx = 0, left_dy = 0;
};

// The JSON keyframe format's names: "constant", "constant-next", "linear", "cubic".
const char* curveSegmentName(CurveSegment segment);
std::optional<CurveSegment> curveSegmentFromName(std::string_view name);

// Keys in strictly increasing time; before the first and after the last key the end value
// holds; with no keys, `default_value` holds.
struct AnimCurve {
  std::vector<CurveKey> keys;
  double default_value = 0;
};

// The curve at time t. Cost: a binary search and, on cubic segments, a few Newton steps.
double evaluateCurve(const AnimCurve& curve, double t);
// The same, the search starting at key *hint (the segment of the previous call) and updating
// it: times that move forward cost O(1) each instead of a binary search. Any hint is right.
double evaluateCurve(const AnimCurve& curve, double t, size_t* hint);
// An upper bound of the curve's total variation within [t0, t1]: a Bézier segment varies no
// more than its control polygon. Constant segments count their jump. Cost: two searches.
double curveVariationBound(const AnimCurve& curve, double t0, double t1);

// A rotation keyed as three angle curves (radians), in the order of `euler`'s sequence, played
// as pre · R(angles) · post: what an FBX node's Lcl Rotation curves with its rotation order and
// its pre- and post-rotations (post already inverted) mean.
struct EulerCurves {
  EulerConvention euler{{{0, 1, 2}}, EulerFrame::kExtrinsic};
  AnimCurve angles[3];
  Quat pre{1, 0, 0, 0};
  Quat post{1, 0, 0, 0};
};

// The rotation at time t (a unit quaternion).
Quat evaluateEulerCurves(const EulerCurves& curves, double t);
// The same with a search hint per angle (evaluateCurve's), for times that move forward.
Quat evaluateEulerCurves(const EulerCurves& curves, double t, size_t (&hints)[3]);
// Every angle's key times, merged: where a track of the curves has its keys.
std::vector<double> eulerCurvesKeyTimes(const EulerCurves& curves);
// An upper bound of the angle the rotation turns within [t0, t1]: the sum of the angles'
// variation bounds (the pre- and post-rotations are fixed, and the angle between rotations is
// invariant under them and subadditive over the three elementary turns).
double eulerCurvesTurnBound(const EulerCurves& curves, double t0, double t1);

}  // namespace rotkey
