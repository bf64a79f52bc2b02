#include "rotkey/refine.hpp"

#include <algorithm>

namespace rotkey {
namespace {

struct Refiner {
  CurveSampler& curve;
  double tolerance;
  SlerpKeys& out;

  // The curve over [u0, u1] of segment k, whose end values are q0 and q1, is appended as keys
  // after q0 (q0 itself is already in `out`).
  void refine(size_t k, double t0, double t1, double u0, double u1, const Quat& q0, Quat q1,
              int depth) {
    if (quatDot(q0, q1) < 0) q1 = -q1;
    double worst = 0;
    for (int j = 1; j < kRefineSamplesPerSegment; ++j) {
      const double s = static_cast<double>(j) / kRefineSamplesPerSegment;
      const Quat target = curve.atSegment(k, u0 + (u1 - u0) * s);
      worst = std::max(worst, angularDistance(slerp(q0, q1, s), target));
    }
    const bool too_wide = angularDistance(q0, q1) > kMaxSlerpSegmentRad;
    if ((worst > tolerance || too_wide) && t1 - t0 > 2 * kMinKeyIntervalSeconds && depth < 60) {
      const double tm = t0 + (t1 - t0) / 2;
      const double um = u0 + (u1 - u0) / 2;
      Quat qm = curve.atSegment(k, um);
      if (quatDot(q0, qm) < 0) qm = -qm;
      refine(k, t0, tm, u0, um, q0, qm, depth + 1);
      const Quat q_mid = out.rotations.back();
      out.keys_inserted++;
      refine(k, tm, t1, um, u1, q_mid, q1, depth + 1);
      return;
    }
    out.max_error_rad = std::max(out.max_error_rad, worst);
    out.times.push_back(t1);
    out.rotations.push_back(q1);
  }
};

}  // namespace

SlerpKeys refineToSlerp(CurveSampler& curve, double tolerance_rad) {
  const Track& track = curve.track();
  SlerpKeys out;
  const size_t n = track.keyCount();
  out.times.push_back(track.times[0]);
  out.rotations.push_back(curve.atSegment(0, 0.0));
  Refiner refiner{curve, tolerance_rad, out};
  for (size_t k = 0; k + 1 < n; ++k) {
    const Quat q0 = out.rotations.back();
    if (track.interpolation == Interpolation::kStep) {
      // A hold followed by a jump is not a curve slerp can approach; the caller writes STEP.
      out.times.push_back(track.times[k + 1]);
      out.rotations.push_back(curve.atSegment(k + 1, 0.0));
      continue;
    }
    refiner.refine(k, track.times[k], track.times[k + 1], 0.0, 1.0, q0, curve.atSegment(k + 1, 0.0),
                   0);
  }
  return out;
}

bool slerpReproduces(const Track& track) {
  switch (track.interpolation) {
    case Interpolation::kStep:
    case Interpolation::kSlerp: return true;
    case Interpolation::kLinear:
      return track.format.representation == Representation::kQuaternion ||
             track.format.representation == Representation::kMatrix;
    default: return false;
  }
}

}  // namespace rotkey
