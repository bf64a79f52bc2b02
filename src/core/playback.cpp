#include "rotkey/playback.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotkey {
namespace {

// glTF 2.0 Appendix C, cubic Hermite spline on one component; dt scales the tangents.
double hermite(double p0, double out0, double p1, double in1, double dt, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * dt * out0 + (-2 * u3 + 3 * u2) * p1 +
         (u3 - u2) * dt * in1;
}

}  // namespace

SegmentPosition locate(const std::vector<double>& times, double t) {
  if (times.size() < 2 || !(t > times.front())) return {0, 0.0};
  if (t >= times.back()) return {times.size() - 1, 0.0};
  const size_t k = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) -
                                       times.begin()) - 1;
  return {k, (t - times[k]) / (times[k + 1] - times[k])};
}

SegmentPosition locate(const std::vector<double>& times, double t, size_t* hint) {
  const size_t n = times.size();
  size_t k = *hint;
  if (n >= 2 && k + 1 < n && t > times.front() && t < times.back()) {
    // Back a few segments, which callers alternating between the ends of an interval ask for.
    for (int step = 0; step < 4 && t < times[k] && k > 0; ++step) {
      if (t >= times[k - 1]) {
        *hint = k - 1;
        return {k - 1, (t - times[k - 1]) / (times[k] - times[k - 1])};
      }
      --k;
    }
    // Forward a few segments before giving up on locality (none if t is before the hint's key).
    for (int step = 0; step < 4 && k + 1 < n && t >= times[k]; ++step, ++k) {
      if (t < times[k + 1]) {
        *hint = k;
        return {k, (t - times[k]) / (times[k + 1] - times[k])};
      }
    }
  }
  const SegmentPosition p = locate(times, t);
  *hint = p.segment;
  return p;
}

RotationCurve::RotationCurve(const Track& track) : RotationCurve(track, track.interpolation) {}

RotationCurve::RotationCurve(const Track& track, Interpolation interpolation)
    : RotationCurve(track, interpolation, track.rotations) {}

RotationCurve::RotationCurve(const Track& track, Interpolation interpolation, std::vector<Quat> keys)
    : track_(track), interpolation_(interpolation), keys_(std::move(keys)) {
  if (interpolation == Interpolation::kCubicSpline) {  // plays components as stored
    signs_ = rotkey::signReport(keys_);
    return;
  }
  signs_ = makeSignsContinuousReporting(keys_);
  if (interpolation == Interpolation::kSquad) {
    squad_controls_ = squadControls(keys_);
  }
}

RotationCurve::RotationCurve(const Track& track, Interpolation interpolation, std::vector<Quat> keys, SignReport signs)
    : track_(track), interpolation_(interpolation), keys_(std::move(keys)), signs_(std::move(signs)) {
  if (interpolation == Interpolation::kSquad) {
    squad_controls_ = squadControls(keys_);
  }
}

const KeyControls& RotationCurve::bezierControlsOf(size_t k, CurveCursor& cursor) const {
  CurveCursor::CachedControls& slot = cursor.bezier_controls_[k % cursor.bezier_controls_.size()];
  if (slot.key != k) {
    slot.controls = bezierKeyControls(track_.times, keys_, k);
    slot.key = k;
  }
  return slot.controls;
}

const BezierSegment& RotationCurve::bezierSegmentOf(size_t k, CurveCursor& cursor) const {
  CurveCursor::CachedSegment& slot = cursor.bezier_segments_[k % cursor.bezier_segments_.size()];
  if (slot.segment != k) {
    slot.curve = BezierSegment(keys_[k], bezierControlsOf(k, cursor).a, bezierControlsOf(k + 1, cursor).b, keys_[k + 1]);
    slot.segment = k;
  }
  return slot.curve;
}

double RotationCurve::generalTurnBound(size_t k, CurveCursor& cursor) const {
  if (k + 1 >= keys_.size()) return 0;
  switch (interpolation_) {
    case Interpolation::kStep: return 0;
    case Interpolation::kSlerp:
    case Interpolation::kNlerp: return angularDistanceUpperBound(keys_[k], keys_[k + 1]);
    case Interpolation::kBezier: {
      if (k - cursor.bezier_bounds_begin_ >= cursor.bezier_turn_bounds_.size()) {
        // The segments ahead too (resampling moves forward), for the two neighbour rates
        // each window computes again.
        constexpr size_t kAhead = 64;
        bezierTurnBoundsOf(track_.times, keys_, k, std::min(keys_.size() - 1, k + kAhead), cursor.bezier_turn_bounds_);
        cursor.bezier_bounds_begin_ = k;
      }
      const double keys_bound = cursor.bezier_turn_bounds_[k - cursor.bezier_bounds_begin_];
      if (keys_bound < std::numeric_limits<double>::infinity()) return keys_bound;
      const Quat& a = bezierControlsOf(k, cursor).a;
      const Quat& b = bezierControlsOf(k + 1, cursor).b;
      return angularDistanceUpperBound(keys_[k], a) + angularDistanceUpperBound(a, b) + angularDistanceUpperBound(b, keys_[k + 1]);
    }
    case Interpolation::kEulerCurves: return eulerCurvesTurnBound(*track_.euler_curves, track_.times[k], track_.times[k + 1]);
    default: return std::numeric_limits<double>::infinity();
  }
}

bool RotationCurve::narrowSegmentsTurnLess(size_t first, size_t end, double angle, CurveCursor& cursor) const {
  const bool bezier = interpolation_ == Interpolation::kBezier;
  if ((!bezier && interpolation_ != Interpolation::kNlerp) || end <= first) return false;
  // Bézier bounds take the neighbours' turns too.
  const size_t from = bezier && first > 0 ? first - 1 : first, to = bezier ? end : end - 1;
  if (cursor.wide_.anyIn(signs_.wide_segments, from, to)) return false;
  const double each = bezier ? kNarrowBezierSegmentBound : kNarrowSegmentTurnBound;
  if (!(static_cast<double>(end - first) * each * (1 + 1e-9) < angle)) return false;  // with room for rounding
  if (!bezier) return true;
  const std::vector<double>& times = track_.times;
  const size_t n = times.size();
  for (size_t k = first; k < end; ++k) {
    const double h = times[k + 1] - times[k];
    if ((k > 0 && !(h <= 2 * (times[k] - times[k - 1]))) || (k + 2 < n && !(h <= 2 * (times[k + 2] - times[k + 1])))) return false;
  }
  return true;
}

bool RotationCurve::derivativesAtKey(size_t k, CurveCursor& cursor, KeyDerivatives* out) const {
  const bool slerp = interpolation_ == Interpolation::kSlerp || (interpolation_ == Interpolation::kLinear && track_.parameters.empty());
  if ((!slerp && interpolation_ != Interpolation::kBezier) || k >= keys_.size()) return false;
  const std::vector<double>& times = track_.times;
  out->in = out->out = Quat(0, 0, 0, 0);
  if (k > 0) {
    const double h = times[k] - times[k - 1];
    out->in = slerp ? slerpEndVelocities(keys_[k - 1], keys_[k], h).second : slerpEndVelocities(bezierControlsOf(k, cursor).b, keys_[k], h / 3).second;
  }
  if (k + 1 < keys_.size()) {
    const double h = times[k + 1] - times[k];
    out->out = slerp ? slerpEndVelocities(keys_[k], keys_[k + 1], h).first : slerpEndVelocities(keys_[k], bezierControlsOf(k, cursor).a, h / 3).first;
  }
  return true;
}

Quat RotationCurve::at(double t, CurveCursor& cursor) const {
  const SegmentPosition p = rotkey::locate(track_.times, t, &cursor.segment_);
  return atSegment(p.segment, p.u, cursor);
}

Quat RotationCurve::insideSegment(size_t k, double u, CurveCursor& cursor) const {
  if (u == 0.0 || k + 1 >= keys_.size()) return quatNormalize(keys_[k]);  // CUBICSPLINE at a key (see atSegment)
  switch (interpolation_) {
    case Interpolation::kStep: return keys_[k];
    case Interpolation::kSlerp: return slerp(keys_[k], keys_[k + 1], u);
    case Interpolation::kNlerp: return nlerp(keys_[k], keys_[k + 1], u);
    case Interpolation::kLinear: {
      if (track_.parameters.empty()) return slerp(keys_[k], keys_[k + 1], u);  // quaternion keys
      const int n = parameterCount(track_.format.representation);
      const double* p = track_.parameters.data();
      return interpolateInRepresentation(track_.format, p + n * k, p + n * (k + 1), u);
    }
    case Interpolation::kBezier:
      return bezierSegmentOf(k, cursor).at(u);
    case Interpolation::kSquad:
      return squadPoint(keys_[k], squad_controls_[k], squad_controls_[k + 1], keys_[k + 1], u);
    case Interpolation::kCubicSpline: {
      const double dt = track_.times[k + 1] - track_.times[k];
      const Quat& p0 = keys_[k];
      const Quat& p1 = keys_[k + 1];
      const Quat& out0 = track_.rotation_out_tangents[k];
      const Quat& in1 = track_.rotation_in_tangents[k + 1];
      const Quat q(hermite(p0.w, out0.w, p1.w, in1.w, dt, u),
                   hermite(p0.x, out0.x, p1.x, in1.x, dt, u),
                   hermite(p0.y, out0.y, p1.y, in1.y, dt, u),
                   hermite(p0.z, out0.z, p1.z, in1.z, dt, u));
      // A Hermite curve through q and -q passes through zero; the spec leaves it undefined.
      return quatLength(q) > 0 ? quatNormalize(q) : p0;
    }
    case Interpolation::kEulerCurves: {
      const double t0 = track_.times[k], t1 = track_.times[k + 1];
      // The same sign as the segment's first key: the curve is continuous between keys.
      return matchSign(keys_[k], evaluateEulerCurves(*track_.euler_curves, std::min(t0 + (t1 - t0) * u, t1), cursor.euler_keys_));
    }
  }
  return keys_[k];
}

void sampleValues(const Track& track, double t, double* out) {
  const int w = track.width;
  const SegmentPosition p = locate(track.times, t);
  const size_t k = p.segment;
  const double* v = track.values.data();
  if (p.u == 0.0 || k + 1 >= track.keyCount() || track.interpolation == Interpolation::kStep) {
    std::copy(v + w * k, v + w * (k + 1), out);
    return;
  }
  if (track.interpolation == Interpolation::kCubicSpline) {
    const double dt = track.times[k + 1] - track.times[k];
    for (int c = 0; c < w; ++c) {
      out[c] = hermite(v[w * k + c], track.out_tangents[w * k + c], v[w * (k + 1) + c],
                       track.in_tangents[w * (k + 1) + c], dt, p.u);
    }
    return;
  }
  // Every other interpolation of vectors is linear (slerp, Bézier and squad are rotation
  // notions; on translation, scale and weights they mean their linear counterpart).
  for (int c = 0; c < w; ++c) out[c] = v[w * k + c] + (v[w * (k + 1) + c] - v[w * k + c]) * p.u;
}

}  // namespace rotkey
