#include "rotkey/anim_curve.hpp"

#include <algorithm>
#include <cmath>

namespace rotkey {
namespace {

// The parameter s in [0, 1] where the Bézier x(s) with x0 = 0, x3 = 1 and inner controls x1, x2
// reaches x. Controls inside [0, 1] (the reader clamps them) make x(s) non-decreasing, so
// bisection always converges; Newton steps inside the bracket make it quick.
double bezierParameterAt(double x1, double x2, double x) {
  const double a = 3 * x1 - 3 * x2 + 1, b = 3 * x2 - 6 * x1, c = 3 * x1;
  double lo = 0, hi = 1, s = x;
  for (int i = 0; i < 80; ++i) {
    const double f = ((a * s + b) * s + c) * s - x;
    // x(s) is within a few ulps of x: rounding allows no closer (and Newton then oscillates).
    if (std::fabs(f) <= 4e-16) return s;
    if (f < 0) lo = s; else hi = s;
    const double df = (3 * a * s + 2 * b) * s + c;
    double next = df > 0 ? s - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == s || hi - lo <= 1e-16) return next;
    s = next;
  }
  return s;
}

// The curve between keys a and b at t, a.time < t < b.time.
double segmentValue(const CurveKey& a, const CurveKey& b, double t) {
  const double h = b.time - a.time;
  const double u = (t - a.time) / h;
  switch (a.to_next) {
    case CurveSegment::kConstant: return a.value;
    case CurveSegment::kConstantNext: return b.value;
    case CurveSegment::kLinear: return a.value * (1 - u) + b.value * u;
    case CurveSegment::kCubic: {
      const double x1 = std::clamp(a.right_dx / h, 0.0, 1.0);
      const double x2 = std::clamp(1 - b.left_dx / h, 0.0, 1.0);
      const double s = bezierParameterAt(x1, x2, u), r = 1 - s;
      const double y1 = a.value + a.right_dy, y2 = b.value - b.left_dy;
      return r * r * r * a.value + 3 * (r * r * s * y1 + r * s * s * y2) + s * s * s * b.value;
    }
  }
  return a.value;
}

// The index of the last key at or before t, for keys.front().time < t < keys.back().time.
size_t keyBefore(const std::vector<CurveKey>& keys, double t) {
  const auto next = std::upper_bound(keys.begin(), keys.end(), t, [](double time, const CurveKey& k) { return time < k.time; });
  return static_cast<size_t>(next - keys.begin()) - 1;
}

// How far the segment from key k to key k + 1 can vary: its control polygon's length.
double segmentVariationBound(const std::vector<CurveKey>& keys, size_t k) {
  const CurveKey& a = keys[k];
  const CurveKey& b = keys[k + 1];
  if (a.to_next != CurveSegment::kCubic) return std::fabs(b.value - a.value);
  const double y1 = a.value + a.right_dy, y2 = b.value - b.left_dy;
  return std::fabs(y1 - a.value) + std::fabs(y2 - y1) + std::fabs(b.value - y2);
}

}  // namespace

const char* curveSegmentName(CurveSegment segment) {
  switch (segment) {
    case CurveSegment::kConstant: return "constant";
    case CurveSegment::kConstantNext: return "constant-next";
    case CurveSegment::kLinear: return "linear";
    case CurveSegment::kCubic: return "cubic";
  }
  return "";
}

std::optional<CurveSegment> curveSegmentFromName(std::string_view name) {
  for (CurveSegment s : {CurveSegment::kConstant, CurveSegment::kConstantNext, CurveSegment::kLinear, CurveSegment::kCubic}) {
    if (name == curveSegmentName(s)) return s;
  }
  return std::nullopt;
}

double evaluateCurve(const AnimCurve& curve, double t) {
  size_t hint = 0;
  return evaluateCurve(curve, t, &hint);
}

double evaluateCurve(const AnimCurve& curve, double t, size_t* hint) {
  const std::vector<CurveKey>& keys = curve.keys;
  if (keys.empty()) return curve.default_value;
  if (!(t > keys.front().time)) return keys.front().value;
  if (t >= keys.back().time) return keys.back().value;
  size_t k = *hint;
  // The hint's segment or the next few; else a search.
  if (k + 1 < keys.size() && t < keys[k].time && k > 0 && t >= keys[k - 1].time) {
    --k;
  } else {
    int step = 0;
    while (step < 4 && k + 1 < keys.size() && t >= keys[k + 1].time) ++k, ++step;
    if (!(k + 1 < keys.size() && t >= keys[k].time && t < keys[k + 1].time)) k = keyBefore(keys, t);
  }
  *hint = k;
  if (t == keys[k].time) return keys[k].value;
  return segmentValue(keys[k], keys[k + 1], t);
}

double curveVariationBound(const AnimCurve& curve, double t0, double t1) {
  const std::vector<CurveKey>& keys = curve.keys;
  if (keys.size() < 2 || !(t1 > keys.front().time) || t0 >= keys.back().time) return 0;
  const size_t first = t0 > keys.front().time ? keyBefore(keys, t0) : 0;
  double bound = 0;
  for (size_t k = first; k + 1 < keys.size() && keys[k].time < t1; ++k) bound += segmentVariationBound(keys, k);
  return bound;
}

Quat evaluateEulerCurves(const EulerCurves& curves, double t) {
  size_t hints[3] = {0, 0, 0};
  return evaluateEulerCurves(curves, t, hints);
}

Quat evaluateEulerCurves(const EulerCurves& curves, double t, size_t (&hints)[3]) {
  const Vec3 angles(evaluateCurve(curves.angles[0], t, &hints[0]), evaluateCurve(curves.angles[1], t, &hints[1]),
                    evaluateCurve(curves.angles[2], t, &hints[2]));
  // Most joints have no pre- or post-rotation: the product with the identity is the same
  // number, without its multiplications.
  Quat q = quatFromEuler(angles, curves.euler);
  if (!(curves.pre == identityQuat())) q = quatMultiply(curves.pre, q);
  if (!(curves.post == identityQuat())) q = quatMultiply(q, curves.post);
  return quatNormalize(q);
}

std::vector<double> eulerCurvesKeyTimes(const EulerCurves& curves) {
  std::vector<double> times;
  for (const AnimCurve& angle : curves.angles) {
    for (const CurveKey& k : angle.keys) times.push_back(k.time);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

double eulerCurvesTurnBound(const EulerCurves& curves, double t0, double t1) {
  return curveVariationBound(curves.angles[0], t0, t1) + curveVariationBound(curves.angles[1], t0, t1) +
         curveVariationBound(curves.angles[2], t0, t1);
}

}  // namespace rotkey
