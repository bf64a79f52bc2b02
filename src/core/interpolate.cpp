#include "rotkey/interpolate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rotkey/slerp_weight.hpp"

namespace rotkey {

Quat slerp(const Quat& a, const Quat& b, double u) {
  const double dot = quatDot(a, b);
  const Quat bb = dot < 0 ? -b : b;
  const double c = std::fabs(dot);
  // Keys up to 120° apart, the common case: the weighted sum, with no trigonometry, and unit
  // to rounding for unit keys without normalising.
  if (c >= kSlerpWeightMinCos && u >= kSlerpWeightMinU && u <= kSlerpWeightMaxU) {
    const SlerpWeights w = slerpWeights(c, u);
    return a * w.a + bb * w.b;
  }
  // Farther, or extrapolating farther: a⁻¹b is the relative rotation; its power by u via
  // log/exp stays accurate for tiny angles (quatExp's series) and at 180° (quatLog's atan2).
  const Quat relative = quatMultiply(quatConjugate(a), bb);
  return quatNormalize(quatMultiply(a, quatPow(relative, u)));
}

std::pair<Quat, Quat> slerpEndVelocities(const Quat& a, const Quat& b, double span) {
  const double cosine = std::clamp(quatDot(a, b), -1.0, 1.0);
  const double angle = std::acos(cosine), sine = std::sqrt(1 - cosine * cosine);
  const double scale = sine > 1e-12 ? angle / sine / span : 1 / span;
  return {(b - a * cosine) * scale, (b * cosine - a) * scale};
}

Quat slerpAsGiven(const Quat& a, const Quat& b, double u) {
  if (quatDot(a, b) >= 0) return slerp(a, b, u);  // the short path is the given one
  // Past a quarter turn on the 4-sphere: a⁻¹b has w < 0, and its power by u follows the arc
  // through b itself (quatLog's angle is in [0, π], so the long way round, as given).
  return quatNormalize(quatMultiply(a, quatPow(quatMultiply(quatConjugate(a), b), u)));
}

Quat nlerp(const Quat& a, const Quat& b, double u) {
  const Quat bb = quatDot(a, b) < 0 ? -b : b;
  return quatNormalize(a * (1 - u) + bb * u);
}

int makeSignsContinuous(std::vector<Quat>& keys) { return makeSignsContinuousReporting(keys).negated; }

namespace {

// |dot| below sin(0.5e-6): 2·acos|dot| > π − 1e-6 without the arccosine.
const double kHalfTurnDot = std::sin(0.5e-6);

// What SignReport notes of a pair of neighbouring keys, k and k + 1, given their dot product:
// rare, so the loops below keep their counts in registers and call this only then.
void noteWidePair(double dot, size_t k, size_t n, SignReport& report) {
  report.wide_segments.push_back(k);
  if (std::fabs(dot) < kHalfTurnDot && report.first_half_turn == n) report.first_half_turn = k;
}

}  // namespace

SignReport signReport(const std::vector<Quat>& keys) {
  SignReport report;
  const size_t n = keys.size();
  report.first_half_turn = n;
  int flips = 0;
  for (size_t k = 1; k < n; ++k) {
    const double dot = quatDot(keys[k - 1], keys[k]);
    flips += dot < 0;
    if (std::fabs(dot) < kNarrowSegmentDot) noteWidePair(dot, k - 1, n, report);
  }
  report.flips = flips;
  return report;
}

SignReport makeSignsContinuousReporting(std::vector<Quat>& keys) {
  ContinuousSigns signs(keys.size());
  signs.makeContinuous(keys.data(), keys.size());
  return std::move(signs).report();
}

ContinuousSigns::ContinuousSigns(size_t count) : count_(count) { report_.first_half_turn = count; }

void ContinuousSigns::makeContinuous(Quat* q, size_t count) {
  if (count == 0) return;
  const size_t first = done_;  // the index of q[0] among all keys
  done_ += count;
  // Each dot product is of the keys as given: key k is negated when key k − 1 was negated
  // xor their dot product is negative (a zero one keeps key k as given). So no product waits
  // on the negation before it, and the loop carries one flag instead of a stored key.
  // The state is in locals for the loops (the rare call below would keep members in memory).
  Quat given_previous = first == 0 ? q[0] : given_previous_;
  bool negated = negated_;
  int flips = 0, negated_count = 0;
  const auto take = [&](size_t k, const Quat& given, double dot) {
    given_previous = given;
    flips += dot < 0;
    negated = negated ? dot > 0 : dot < 0;
    if (negated) {
      q[k] = -given;
      ++negated_count;
    }
  };
  size_t k = first == 0 ? 1 : 0;
  while (k < count) {
    // Narrow pairs in a loop of their own: a call in it would keep its values in memory.
    for (; k < count; ++k) {
      const Quat given = q[k];
      const double dot = quatDot(given_previous, given);
      if (std::fabs(dot) < kNarrowSegmentDot) break;
      take(k, given, dot);
    }
    if (k == count) break;
    const Quat given = q[k];
    const double dot = quatDot(given_previous, given);
    noteWidePair(dot, first + k - 1, count_, report_);
    take(k, given, dot);
    ++k;
  }
  given_previous_ = given_previous;
  negated_ = negated;
  report_.flips += flips;
  report_.negated += negated_count;
}

BezierControls bezierControls(const std::vector<double>& times, const std::vector<Quat>& keys) {
  const size_t n = keys.size();
  BezierControls c{std::vector<Quat>(n), std::vector<Quat>(n)};
  for (size_t i = 0; i < n; ++i) {
    const KeyControls k = bezierKeyControls(times, keys, i);
    c.a[i] = k.a;
    c.b[i] = k.b;
  }
  return c;
}

KeyControls bezierKeyControls(const std::vector<double>& times, const std::vector<Quat>& keys, size_t i) {
  const size_t n = keys.size();
  if (n == 1) return {keys[0], keys[0]};
  if (i == 0) return {slerp(keys[0], keys[1], 1.0 / 3.0), keys[0]};
  if (i + 1 == n) return {keys[n - 1], slerp(keys[n - 1], keys[n - 2], 1.0 / 3.0)};
  const double h_before = times[i] - times[i - 1];
  const double h_after = times[i + 1] - times[i];
  const Quat doubled = slerp(keys[i - 1], keys[i], 1 + h_after / h_before);
  // Bisect: slerp at a half is the normalised sum of the ends (the second on the first's side).
  const Quat bisected = quatNormalize(doubled + matchSign(doubled, keys[i + 1]));
  // a at a third of the way from q_i to A, b at −h₋/h₊ of the way from q_i to a: the same great
  // circle, so b is at −h₋/(3h₊) of the way to A. A third is every key's u: its series'
  // coefficients are computed once.
  static const SlerpWeightsAt kThird(1.0 / 3.0, SlerpWeightsAt::kMaxTerms);
  const Quat& q = keys[i];
  const Quat target = matchSign(q, bisected);
  const double cos_angle = quatDot(q, target);
  const int terms = SlerpWeightsAt::termsFor(1 - cos_angle);
  Quat a;
  if (terms <= SlerpWeightsAt::kMaxTerms) {
    const SlerpWeights w = kThird(cos_angle - 1, terms);
    a = q * w.a + target * w.b;
  } else {
    a = slerp(q, target, 1.0 / 3.0);
  }
  return {a, slerp(q, target, -h_before / (3 * h_after))};
}

std::vector<double> bezierTurnBoundsFromKeys(const std::vector<double>& times, const std::vector<Quat>& keys) {
  std::vector<double> bounds;
  if (keys.size() >= 2) bezierTurnBoundsOf(times, keys, 0, keys.size() - 1, bounds);
  return bounds;
}

void bezierTurnBoundsOf(const std::vector<double>& times, const std::vector<Quat>& keys, size_t begin, size_t end, std::vector<double>& bounds) {
  const size_t n = keys.size();
  bounds.clear();
  if (n < 2 || begin >= end) return;
  bounds.reserve(end - begin);
  size_t k = begin;
  // A quarter turn of rotation is an eighth of the 4-D circle: Bisect's points are then less
  // than a quarter circle apart, so it takes them as they are, between them. The margin
  // covers rounding in the keys' own slerps.
  constexpr double kMaxReach = kPi / 2 * (1 - 1e-9);
  // θ_j/h_j, the keys' turn rate over segment j, for j = k−1, k, k+1 as k goes: then
  // θ_{k−1}·h_k/h_{k−1} is h_k times the rate before, with one division a segment.
  const auto rate = [&](size_t j) { return angularDistanceUpperBound(keys[j], keys[j + 1]) / (times[j + 1] - times[j]); };
  double before = k > 0 ? rate(k - 1) : 0, current = rate(k), after = 0;
  for (; k < end; ++k) {
    after = k + 2 < n ? rate(k + 1) : 0;
    const double h = times[k + 1] - times[k];
    const double out_reach = h * std::max(current, before);  // 3α: the farther of Double's and Bisect's second point from q_k
    const double in_reach = h * std::max(current, after);    // 3β, the same seen from q_{k+1}
    bounds.push_back(out_reach >= kMaxReach || in_reach >= kMaxReach ? std::numeric_limits<double>::infinity()
                                                                      : h * current + 2.0 / 3.0 * (out_reach + in_reach));
    before = current;
    current = after;
  }
}

Quat bezierPoint(const Quat& p0, const Quat& p1, const Quat& p2, const Quat& p3, double u) {
  // Slerp by the weights is unit to rounding without normalising; the result is normalised once.
  const Quat q01 = slerp(p0, p1, u), q12 = slerp(p1, p2, u), q23 = slerp(p2, p3, u);
  return quatNormalize(slerp(slerp(q01, q12, u), slerp(q12, q23, u), u));
}

std::vector<Quat> squadControls(const std::vector<Quat>& keys) {
  const size_t n = keys.size();
  std::vector<Quat> s(n);
  for (size_t i = 0; i < n; ++i) {
    const Quat& q = keys[i];
    const Quat& before = keys[i == 0 ? 0 : i - 1];
    const Quat& after = keys[i + 1 < n ? i + 1 : i];
    const Quat inverse = quatConjugate(q);
    const Vec3 sum = quatLog(quatMultiply(inverse, after)) + quatLog(quatMultiply(inverse, before));
    s[i] = quatNormalize(quatMultiply(q, quatExp(sum * -0.25)));
  }
  return s;
}

Quat squadPoint(const Quat& q0, const Quat& s0, const Quat& s1, const Quat& q1, double u) {
  // Shoemake's slerps are the great-circle arcs between the points as they are: the keys were
  // made sign-continuous first, and s_i follows q_i's sign. A slerp taking the short path on
  // its own flips an inner point where the two arcs' points are more than a quarter turn apart
  // on the 4-sphere (keys far apart), and the curve jumps by up to 180° between two instants.
  return slerpAsGiven(slerpAsGiven(q0, q1, u), slerpAsGiven(s0, s1, u), 2 * u * (1 - u));
}

}  // namespace rotkey
