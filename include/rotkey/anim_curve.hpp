// Animation curves keyed per component, as FBX and the animation packages that write it key
// them: each Euler angle (or coordinate) has keys of its own, and each key says how the curve
// goes on to the next one.
#pragma once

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

// Keys in strictly increasing time; before the first and after the last key the end value
// holds; with no keys, `default_value` holds.
struct AnimCurve {
  std::vector<CurveKey> keys;
  double default_value = 0;
};

// The curve at time t. Cost: a binary search and, on cubic segments, a few Newton steps.
double evaluateCurve(const AnimCurve& curve, double t);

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

}  // namespace rotkey
