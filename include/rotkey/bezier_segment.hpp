// One segment of the quaternion Bézier spline (interpolate.hpp), set up once for the many points
// that sampling and the tolerance checks take of it.
#pragma once

#include "rotkey/quat.hpp"

namespace rotkey {

// The spherical Bézier (p0, p1, p2, p3) by de Casteljau's six slerps, as bezierPoint evaluates
// it, with the weights of all six from one SlerpWeightsAt: at one u they share the series'
// coefficients, and the legs' angles bound every inner pair's (by the triangle inequality, the
// points of one level are no farther apart than the widest leg above them), so the number of
// terms is fixed per segment. A point then costs six short polynomials instead of six slerps.
// Segments with a leg wider than 120° of rotation are left to bezierPoint.
// Agrees with bezierPoint to within a few units of the last place. Controls as the spline
// makes them: sign-continuous with their neighbours.
class BezierSegment {
 public:
  BezierSegment() = default;
  BezierSegment(const Quat& p0, const Quat& p1, const Quat& p2, const Quat& p3);
  // The point at u in [0, 1], unit.
  Quat at(double u) const;

 private:
  Quat p_[4];
  double d_[3] = {0, 0, 0};  // cos φ − 1 of each leg (p_j, p_{j+1})
  int terms_ = 0;            // SlerpWeightsAt's; 0 where bezierPoint evaluates
};

}  // namespace rotkey
