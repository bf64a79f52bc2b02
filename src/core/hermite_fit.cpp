#include "rotkey/hermite_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rotkey/chord.hpp"
#include "rotkey/key_snap.hpp"
#include "rotkey/resample.hpp"

namespace rotkey {
namespace {

// The part of d orthogonal to the unit quaternion q: a unit curve's derivative has none along
// q, a difference quotient a little, of second order.
Quat tangentPart(const Quat& q, const Quat& d) { return d - q * quatDot(q, d); }

Quat roundedToFloat32(const Quat& q) {
  return Quat(static_cast<float>(q.w), static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z));
}

// One CUBICSPLINE segment as a polynomial p(s) = a0 + a1 s + a2 s² + a3 s³ in s = (t − t0)/T
// (glTF 2.0 Appendix C with the tangents scaled by T), and bounds of its derivatives over it.
struct HermiteSegment {
  Quat a0, a1, a2, a3;
  double t0 = 0, inverse_span = 0;
  double speed = 0;         // sup over the segment of |dp/dt|
  double acceleration = 0;  // sup over the segment of |d²p/dt²|

  HermiteSegment(double start, Quat p0, Quat m0, double end, Quat p1, Quat m1, bool float32) : t0(start) {
    if (float32) p0 = roundedToFloat32(p0), m0 = roundedToFloat32(m0), p1 = roundedToFloat32(p1), m1 = roundedToFloat32(m1);
    const double span = end - start;
    inverse_span = 1 / span;
    a0 = p0;
    a1 = m0 * span;
    a2 = (p1 - p0) * 3.0 - m0 * (2 * span) - m1 * span;
    a3 = (p0 - p1) * 2.0 + m0 * span + m1 * span;
    // dp/ds is quadratic: within the larger of its ends plus |p'''|/8 = 6|a3|/8 of their line.
    const double end_speed = std::max(quatLength(a1), quatLength(a1 + a2 * 2.0 + a3 * 3.0));
    speed = (end_speed + 0.75 * quatLength(a3)) * inverse_span;
    // d²p/ds² is linear: largest at an end.
    acceleration = std::max(quatLength(a2 * 2.0), quatLength(a2 * 2.0 + a3 * 6.0)) * inverse_span * inverse_span;
  }
  Quat at(double t) const {
    const double s = (t - t0) * inverse_span;
    return ((a3 * s + a2) * s + a1) * s + a0;
  }
};

// A segment's playback against the curve at the points from key i to key j, as far as the
// scan went: it stops after the first interval whose bound passes `stop`.
struct SegmentScan {
  double worst = 0;  // the largest bound of |curve − playback| in R⁴, at or between points
  double sum_squared = 0;  // of the angles at the points, if summed
  size_t points = 0;
};

// Halvings of a gap between neighbouring points where the bound of the error between them
// leaves the tolerance: each quarters the bend allowance.
constexpr int kMaxGapHalvings = 12;

template <bool kSum>
class SegmentScanner {
 public:
  // `limit`: the tolerance as an R⁴ distance, or infinite.
  SegmentScanner(const HermiteSegment& h, const HermiteFitOptions& options, CurveSampler& curve, double limit)
      : h_(h), options_(options), curve_(curve), limit_(limit) {}

  SegmentScan scan(const KeySequence& keys, const CheckPoints& checks, size_t i, size_t j, double stop) {
    start(keys.times[i], keys.values[i]);
    for (size_t k = i; k < j; ++k) {
      for (size_t c = checks.begin[k]; c < checks.begin[k + 1]; ++c) next(checks.times[c], checks.values[c]);
      next(keys.times[k + 1], keys.values[k + 1]);
      if (scan_.worst > stop) break;
    }
    return scan_;
  }
  // One interval, from (t0, q0) to (t1, q1) with `count` points between.
  SegmentScan scan(double t0, const Quat& q0, const double* times, const Quat* values, size_t count, double t1, const Quat& q1) {
    start(t0, q0);
    for (size_t c = 0; c < count; ++c) next(times[c], values[c]);
    next(t1, q1);
    return scan_;
  }

 private:
  struct Point {
    double t;
    Quat value;     // the curve's
    double error;   // |curve − playback|, sign-matched
    double length;  // |p|
  };

  void start(double t, const Quat& value) {
    previous_ = point(t, value);
    scan_.worst = previous_.error;
  }
  void next(double t, const Quat& value) {
    const Point p = point(t, value);
    scan_.worst = std::max(scan_.worst, between(previous_, p, options_.curve_excess, 0));
    previous_ = p;
  }

  Point point(double t, const Quat& value) {
    const Quat p = h_.at(t);
    const double length = quatLength(p);
    const double error = std::sqrt(chordSquared(value, p * (1 / length)));
    if constexpr (kSum) {
      scan_.sum_squared += squaredAngleFromChordSquared(error * error);
      ++scan_.points;
    }
    return {t, value, error, length};
  }

  // The largest |curve − playback| between neighbouring points a and b. The difference of two
  // C² curves strays from the line between its ends by at most gap²/8 of its second
  // derivative: the curve's (an arc's speed squared, or `curve_excess` of the check spacing)
  // plus the playback's, p/|p|, which is at most |p''|/r + 3|p'|²/r² where |p| >= r. Where
  // that leaves the tolerance, the gap is halved at a point of the curve (`curve`).
  double between(const Point& a, const Point& b, double curve_excess, int depth) {
    const double gap = b.t - a.t;
    const double r = std::min(a.length, b.length) - 0.5 * gap * h_.speed;
    if (!(r > 0)) return std::numeric_limits<double>::infinity();
    const double played = h_.acceleration / r + 3 * h_.speed * h_.speed / (r * r);
    double curve = curve_excess;
    if (options_.arcs_between_points) {
      // An arc of angle θ (between the quaternions) in time `gap` bends by (θ/gap)²; θ <= c/√(1 − c²/4).
      const double c2 = chordSquared(a.value, b.value);
      curve = c2 / (1 - 0.25 * c2) / 8;
    }
    const double ends = std::max(a.error, b.error);
    const double bound = ends + curve + gap * gap / 8 * played;
    // With a tolerance, halved only where it is left and could be kept; without, to the slack.
    const bool enough = std::isfinite(limit_) ? bound <= limit_ || ends >= limit_ : bound <= ends + options_.slack;
    if (enough || depth == kMaxGapHalvings) return bound;
    const double t = a.t + 0.5 * gap;
    const Point middle = point(t, curve_.at(t));
    return std::max(between(a, middle, curve_excess / 4, depth + 1), between(middle, b, curve_excess / 4, depth + 1));
  }

  const HermiteSegment& h_;
  const HermiteFitOptions& options_;
  CurveSampler& curve_;
  double limit_;
  SegmentScan scan_;
  Point previous_{};
};

// The curve's derivative at t from one side, q = c(t): (3 c(t) − 4 c(t ± δ) + c(t ± 2δ)) / (∓2δ),
// exact for quadratics (δ < 0: from the left).
Quat curveDerivative(CurveSampler& curve, double t, const Quat& q, double delta) {
  const Quat c1 = matchSign(q, curve.at(t + delta)), c2 = matchSign(q, curve.at(t + 2 * delta));
  return tangentPart(q, (c1 * 4.0 - c2 - q * 3.0) * (1 / (2 * delta)));
}

// The curve's one-sided derivatives at t, for q = c(t) of either sign, where t is (within its
// snap, as sampleGrid takes it) an input key of a curve that has them in closed form.
bool exactDerivativesAt(CurveSampler& curve, double t, const Quat& q, KeyDerivatives* out) {
  const std::vector<double>& times = curve.track().times;
  if (times.empty()) return false;
  const double key = snapToKey(times, t);  // t itself unless an input key is within its snap
  const SegmentPosition p = curve.locate(key);
  if (p.u != 0 || times[p.segment] != key || !curve.derivativesAtKey(p.segment, out)) return false;
  if (quatDot(q, curve.keys()[p.segment]) < 0) out->in = -out->in, out->out = -out->out;
  return true;
}

// Each key's one-sided derivatives of the curve: the in-tangent from the left, the out-tangent
// from the right, so a corner of the curve at a key keeps both sides. The first key's
// in-tangent and the last key's out-tangent are zero (glTF plays neither).
struct HermiteTangents {
  std::vector<Quat> in, out;
};

// A key with the curve's one-sided tangents.
struct TangentKey {
  double t;
  Quat value, in, out;
};

// The keys and check points of the fit: the given ones, with keys inserted (at the middle,
// halving again) into every interval that one Hermite segment cannot play within the tolerance
// with either the curve's tangents or slerp's: a cubic bends a fast arc by up to θ⁴/384, which
// slerp, and so LINEAR's refinement, does not see.
class Splitter {
 public:
  Splitter(CurveSampler& curve, const HermiteFitOptions& options, double limit) : curve_(curve), options_(options), limit_(limit) {}

  void split(const KeySequence& keys, const HermiteTangents& tangents, const CheckPoints& checks) {
    const size_t n = keys.times.size();
    keys_.times.reserve(n), keys_.values.reserve(n), tangents_.in.reserve(n), tangents_.out.reserve(n);
    checks_.begin.reserve(n), checks_.times.reserve(checks.times.size()), checks_.values.reserve(checks.values.size());
    for (size_t k = 0; k < n; ++k) {
      const TangentKey key{keys.times[k], keys.values[k], tangents.in[k], tangents.out[k]};
      if (k == 0) {
        append(key);
        continue;
      }
      const TangentKey from = previous_;  // a copy: appending moves previous_
      into(from, key, checks, checks.begin[k - 1], checks.begin[k], 0);
    }
    checks_.begin.push_back(checks_.times.size());
  }

  KeySequence keys_;
  HermiteTangents tangents_;
  CheckPoints checks_;

 private:
  void append(const TangentKey& key) {
    if (!keys_.times.empty()) checks_.begin.push_back(pending_begin_);
    keys_.times.push_back(key.t), keys_.values.push_back(key.value), tangents_.in.push_back(key.in), tangents_.out.push_back(key.out);
    pending_begin_ = checks_.times.size();
    previous_ = key;
  }
  void appendChecks(const CheckPoints& checks, size_t begin, size_t end) {
    checks_.times.insert(checks_.times.end(), checks.times.begin() + static_cast<std::ptrdiff_t>(begin), checks.times.begin() + static_cast<std::ptrdiff_t>(end));
    checks_.values.insert(checks_.values.end(), checks.values.begin() + static_cast<std::ptrdiff_t>(begin), checks.values.begin() + static_cast<std::ptrdiff_t>(end));
  }

  bool within(const TangentKey& a, const TangentKey& b, const CheckPoints& checks, size_t begin, size_t end) {
    const auto worst = [&](const Quat& m0, const Quat& m1) {
      const HermiteSegment h(a.t, a.value, m0, b.t, b.value, m1, options_.float32);
      return SegmentScanner<false>(h, options_, curve_, limit_)
          .scan(a.t, a.value, checks.times.data() + begin, checks.values.data() + begin, end - begin, b.t, b.value)
          .worst;
    };
    if (worst(a.out, b.in) <= limit_) return true;
    const auto [m0, m1] = slerpEndVelocities(a.value, b.value, b.t - a.t);
    return worst(m0, m1) <= limit_;
  }

  // The interval from the last key appended, a, to b, with the points [begin, end) of `checks`.
  void into(const TangentKey& a, const TangentKey& b, const CheckPoints& checks, size_t begin, size_t end, int depth) {
    double middle = a.t + 0.5 * (b.t - a.t);
    if (options_.float32) middle = static_cast<float>(middle);
    if (depth >= 24 || b.t - a.t <= 2 * kMinRefineSeconds || !(middle > a.t && middle < b.t) || within(a, b, checks, begin, end)) {
      appendChecks(checks, begin, end);
      append(b);
      return;
    }
    const Quat q = matchSign(a.value, curve_.at(middle));
    const double delta = 1e-3 * (middle - a.t);
    const TangentKey m{middle, q, curveDerivative(curve_, middle, q, -delta), curveDerivative(curve_, middle, q, delta)};
    const size_t split = static_cast<size_t>(std::lower_bound(checks.times.begin() + static_cast<std::ptrdiff_t>(begin),
                                                              checks.times.begin() + static_cast<std::ptrdiff_t>(end), middle) - checks.times.begin());
    size_t after = split;
    while (after < end && checks.times[after] == middle) ++after;  // the key is there
    into(a, m, checks, begin, split, depth + 1);
    into(m, b, checks, after, end, depth + 1);
  }

  CurveSampler& curve_;
  const HermiteFitOptions& options_;
  double limit_;
  TangentKey previous_{};
  size_t pending_begin_ = 0;
};

class Fitter {
 public:
  Fitter(CurveSampler& curve, const KeySequence& keys, const HermiteTangents& tangents, const CheckPoints& checks, const HermiteFitOptions& options,
         double limit)
      : curve_(curve), keys_(keys), tangents_(tangents), checks_(checks), options_(options), limit_(limit) {}

  HermiteFit fit() {
    const size_t n = keys_.times.size();
    HermiteFit out;
    if (n == 0) return out;
    out.times.push_back(keys_.times[0]);
    out.values.push_back(keys_.values[0]);
    out.in_tangents.push_back(Quat(0, 0, 0, 0));
    double worst = 0, sum_squared = 0;
    size_t points = 0;
    for (size_t at = 0; at + 1 < n;) {
      const Reach reach = farthestReach(at);
      if (!options_.measure && last_pass_.i == at && last_pass_.j == reach.j && !reach.slerp) {
        worst = std::max(worst, last_pass_.worst);  // as the search saw it, whole
      } else {
        const HermiteSegment h = segment(at, reach.j, reach.slerp);
        const SegmentScan scan = SegmentScanner<true>(h, options_, curve_, limit_).scan(keys_, checks_, at, reach.j, std::numeric_limits<double>::infinity());
        worst = std::max(worst, scan.worst);
        // The segment's end point is the next one's start: counted once.
        sum_squared += scan.sum_squared, points += scan.points - (reach.j + 1 < n ? 1 : 0);
      }
      const auto [m0, m1] = tangentsOf(at, reach.j, reach.slerp);
      out.out_tangents.push_back(m0);
      out.times.push_back(keys_.times[reach.j]);
      out.values.push_back(keys_.values[reach.j]);
      out.in_tangents.push_back(m1);
      at = reach.j;
    }
    out.out_tangents.push_back(Quat(0, 0, 0, 0));
    out.max_error_rad = angleFromChordSquared(worst * worst);
    out.rms_error_rad = options_.measure && points > 0 ? std::sqrt(sum_squared / static_cast<double>(points)) : 0;
    return out;
  }

 private:
  struct Reach {
    size_t j;
    bool slerp;  // the one interval within only with slerp's tangents
  };

  std::pair<Quat, Quat> tangentsOf(size_t i, size_t j, bool slerp) const {
    if (slerp) return slerpEndVelocities(keys_.values[i], keys_.values[j], keys_.times[j] - keys_.times[i]);
    return {tangents_.out[i], tangents_.in[j]};
  }
  HermiteSegment segment(size_t i, size_t j, bool slerp) const {
    const auto [m0, m1] = tangentsOf(i, j, slerp);
    return HermiteSegment(keys_.times[i], keys_.values[i], m0, keys_.times[j], keys_.values[j], m1, options_.float32);
  }
  bool within(size_t i, size_t j, bool slerp) {
    const double worst = worstOf(i, j, slerp);
    if (worst > limit_) return false;
    last_pass_ = {i, j, worst};
    return true;
  }
  double worstOf(size_t i, size_t j, bool slerp) const {
    return SegmentScanner<false>(segment(i, j, slerp), options_, curve_, limit_).scan(keys_, checks_, i, j, limit_).worst;
  }

  // From `at`, the last segment's length tried first: neighbouring segments are often alike.
  Reach farthestReach(size_t at) {
    const size_t last = keys_.times.size() - 1;
    if (!within(at, at + 1, false)) {
      // Kept whatever it shows; slerp's tangents where they do better.
      const double curve_worst = worstOf(at, at + 1, false), slerp_worst = worstOf(at, at + 1, true);
      return {at + 1, slerp_worst < curve_worst};
    }
    if (!std::isfinite(limit_)) return {at + 1, false};
    size_t good = at + 1, bad = last + 1;
    const size_t guess = std::min(last, at + std::max<size_t>(2, length_));
    if (guess > good && !within(at, guess, false)) bad = guess;
    if (bad > last) good = std::max(good, guess);
    for (size_t step = 2 * (good - at); bad > last && good < last; step *= 2) {
      const size_t j = std::min(last, at + step);
      if (!within(at, j, false)) {
        bad = j;
        break;
      }
      good = j;
    }
    while (bad - good > 1 && good < last) {
      const size_t j = good + (bad - good) / 2;
      if (within(at, j, false)) {
        good = j;
      } else {
        bad = j;
      }
    }
    length_ = good - at;
    return {good, false};
  }

  // The last segment the search found within, and its bound.
  struct Pass {
    size_t i = 0, j = 0;
    double worst = 0;
  };

  CurveSampler& curve_;
  const KeySequence& keys_;
  const HermiteTangents& tangents_;
  const CheckPoints& checks_;
  const HermiteFitOptions& options_;
  double limit_;
  size_t length_ = 2;
  Pass last_pass_;
};

}  // namespace

HermiteFit fitHermite(CurveSampler& curve, const KeySequence& keys, const CheckPoints& checks, const HermiteFitOptions& options) {
  const size_t n = keys.times.size();
  HermiteTangents tangents;
  tangents.in.assign(n, Quat(0, 0, 0, 0));
  tangents.out.assign(n, Quat(0, 0, 0, 0));
  for (size_t k = 0; k < n; ++k) {
    const double t = keys.times[k];
    const Quat& q = keys.values[k];
    // At an input key slerp and Bézier curves have their one-sided derivatives in closed form
    // (mostly every key: grids fall on keys, and reduction in place keeps only them).
    KeyDerivatives exact;
    if (exactDerivativesAt(curve, t, q, &exact)) {
      if (k > 0) tangents.in[k] = exact.in;
      if (k + 1 < n) tangents.out[k] = exact.out;
      continue;
    }
    if (k > 0) tangents.in[k] = curveDerivative(curve, t, q, -1e-3 * (t - keys.times[k - 1]));
    if (k + 1 < n) tangents.out[k] = curveDerivative(curve, t, q, 1e-3 * (keys.times[k + 1] - t));
  }
  const double limit = options.tolerance_rad > 0 ? std::sqrt(chordSquaredFromAngle(options.tolerance_rad)) : std::numeric_limits<double>::infinity();
  // Without a tolerance every key is kept and nothing is split.
  if (!std::isfinite(limit)) return Fitter(curve, keys, tangents, checks, options, limit).fit();
  Splitter splitter(curve, options, limit);
  splitter.split(keys, tangents, checks);
  return Fitter(curve, splitter.keys_, splitter.tangents_, splitter.checks_, options, limit).fit();
}

}  // namespace rotkey
