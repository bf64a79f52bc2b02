// Interpolation between unit quaternions: slerp, nlerp, the quaternion Bézier spline of the
// lecture, and squad. All take the short path: q and -q are the same rotation, so the sign of
// the second key is chosen to make the dot product with the first non-negative.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "rotkey/quat.hpp"

namespace rotkey {

// The velocities of slerp from a to b (b on a's side) over `span` seconds at its start and at
// its end, in R⁴ per second: tangent to the unit sphere at a and at b.
std::pair<Quat, Quat> slerpEndVelocities(const Quat& a, const Quat& b, double span);

// Spherical linear interpolation on the short path, a·(a⁻¹b)^u with b's sign matched to a.
// Any u (u < 0 or u > 1 extrapolates along the same great circle). Accurate at 0° (no 0/0)
// and at 180° (the angle comes from atan2, not acos). Keys up to 120° apart, with u in
// [−2, 3], are weighed by slerpWeights instead; unit keys give a unit result to rounding.
Quat slerp(const Quat& a, const Quat& b, double u);
// Slerp along the great circle from a through b as they are, without matching b's sign to a:
// past a quarter turn apart on the 4-sphere (dot < 0) it takes the long way, as Shoemake's
// constructions on sign-continuous keys mean. dot >= 0: slerp itself. Undefined for b = −a.
Quat slerpAsGiven(const Quat& a, const Quat& b, double u);
// Normalised linear interpolation on the short path.
Quat nlerp(const Quat& a, const Quat& b, double u);

// Negates keys so that every neighbour's dot product is >= 0 (ozz FixupQuaternions): the
// same rotations, and the precondition of every spline below. Returns how many were negated.
int makeSignsContinuous(std::vector<Quat>& keys);

// The neighbours' dot products of keys as given, as inspect and resample report them: how many
// are negative (sign flips), and the first pair half a turn apart (2·acos|dot| > π − 1e-6,
// where the direction of the short path is undefined).
struct SignReport {
  int flips = 0;
  size_t first_half_turn = 0;  // the first key of that pair; keys.size() when there is none
  int negated = 0;             // what makeSignsContinuous negated (0 from signReport)
  // The segments k whose keys' |dot| is below kNarrowSegmentDot, in order: with signs made
  // continuous, every other segment turns less than 10°. Real motion has few wide ones, so a
  // walk over the segments can bound their turn without a look at each.
  std::vector<size_t> wide_segments;
};
// Whether a list of wide segments (SignReport's, the same one at every call) has one in
// [from, to]: a place in it, so that questions moving forward along the keys, as walks ask
// them, pay for each wide segment once.
class WideSegmentCursor {
 public:
  bool anyIn(const std::vector<size_t>& wide, size_t from, size_t to) {
    // Mostly `from` lies between the same two wide segments as at the last call.
    if (!(from >= lowest_from_ && from <= at_)) moveTo(wide, from);
    return at_ <= to;
  }

 private:
  void moveTo(const std::vector<size_t>& wide, size_t from) {
    while (next_ > 0 && wide[next_ - 1] >= from) --next_;
    while (next_ < wide.size() && wide[next_] < from) ++next_;
    lowest_from_ = next_ > 0 ? wide[next_ - 1] + 1 : 0;
    at_ = next_ < wide.size() ? wide[next_] : static_cast<size_t>(-1);
  }

  size_t next_ = 0;  // the first wide segment not before the last `from`
  // The `from`s for which next_ stays: after the wide segment before it, up to wide[next_]
  // (at_, or the largest size_t when there is none). Empty until the first call.
  size_t lowest_from_ = 1;
  size_t at_ = 0;
};
constexpr double kNarrowSegmentDot = 0.99619469809174553;  // cos 5°, the half-angle of 10°
// What angularDistanceUpperBound gives such a pair at most: π·sin 5° (before rounding).
constexpr double kNarrowSegmentTurnBound = kPi * 0.08715574274765817;
SignReport signReport(const std::vector<Quat>& keys);
// makeSignsContinuous, reporting the keys as they were given, in the same pass.
SignReport makeSignsContinuousReporting(std::vector<Quat>& keys);
// The same over keys that come a block at a time, such as a reader's while they are still in
// cache: makeContinuous() each block in order, then report(). Keys and report are those of one
// makeSignsContinuousReporting of them all.
class ContinuousSigns {
 public:
  explicit ContinuousSigns(size_t count);  // how many keys there are in all
  // The next `count` keys, as given, made continuous in place.
  void makeContinuous(Quat* keys, size_t count);
  SignReport report() && { return std::move(report_); }

 private:
  size_t count_;
  size_t done_ = 0;        // keys made continuous so far
  Quat given_previous_;    // the last of them, as it was given
  bool negated_ = false;   // whether it was negated
  SignReport report_;
};

// Control points of the cubic quaternion Bézier spline through keys q_i at times t_i
// (lecture, "单位四元数空间插值曲线的几何构造"), keys already sign-continuous:
//   segment i, from q_i to q_{i+1}, is the spherical Bézier (q_i, a_i, b_{i+1}, q_{i+1})
//   evaluated by de Casteljau with slerp.
// Interior keys, with h₋ = t_i − t_{i−1} and h₊ = t_{i+1} − t_i:
//   D_i = slerp(q_{i−1}, q_i, 1 + h₊/h₋)       Double(q_{i−1}, q_i) when h₋ = h₊
//   A_i = slerp(D_i, q_{i+1}, 1/2)              Bisect(D_i, q_{i+1})
//   a_i = slerp(q_i, A_i, 1/3)                  a third of the central-difference step
//   b_i = slerp(q_i, a_i, −h₋/h₊)               Double(a_i, q_i) when h₋ = h₊
// so the angular velocity 3·log(q_i⁻¹a_i)/h₊ leaving q_i equals 3·log(b_i⁻¹q_i)/h₋ arriving:
// the spline is C1 in time, not only in the curve parameter, and for uniform keys it is
// exactly the lecture's Bisect/Double construction (Catmull–Rom tangents).
// End conditions: a_0 = slerp(q_0, q_1, 1/3) and b_{n−1} = slerp(q_{n−1}, q_{n−2}, 1/3), so
// the first and last segments leave and arrive along their chords; two keys give slerp.
struct BezierControls {
  std::vector<Quat> a;  // outgoing control point of each key (a.back() unused)
  std::vector<Quat> b;  // incoming control point of each key (b.front() unused)
};
// Precondition: times strictly increasing, keys.size() == times.size() >= 1.
BezierControls bezierControls(const std::vector<double>& times, const std::vector<Quat>& keys);
// The controls (a_i, b_i) of key i alone, as bezierControls computes them: they depend on keys
// i−1, i and i+1 only, so a curve sampled in a few segments needs only their keys' controls.
struct KeyControls {
  Quat a, b;
};
KeyControls bezierKeyControls(const std::vector<double>& times, const std::vector<Quat>& keys, size_t i);
// For each segment k (from key k to key k+1), an upper bound of the angle the Bézier segment
// turns, from the keys alone: θ_k + 2α + 2β, with θ_j bounding the angle from key j to j+1,
// α = |q_k a_k| ≤ max(θ_{k−1}·h_k/h_{k−1}, θ_k)/3 and β = |b_{k+1} q_{k+1}| ≤
// max(θ_k, θ_{k+1}·h_k/h_{k+1})/3 (Double moves by the ratio of the intervals, Bisect stays
// inside a ball holding both its points, the control a third of the way). The ball must be
// convex and Bisect's points within a quarter turn of each other, so where a max reaches 90°
// there is no such bound: +inf. keys.size() − 1 entries (none for fewer than two keys).
std::vector<double> bezierTurnBoundsFromKeys(const std::vector<double>& times, const std::vector<Quat>& keys);
// The same bounds of segments [begin, end) only (end at most keys.size() − 1), with the same
// values, into `bounds`: for a curve that needs a few of them.
void bezierTurnBoundsOf(const std::vector<double>& times, const std::vector<Quat>& keys, size_t begin, size_t end, std::vector<double>& bounds);
// A Bézier segment's bound when it and its neighbours are narrow (their keys less than 10°
// apart, see SignReport) and its interval is at most twice either neighbour's: with θ_j ≤ π·sin 5°
// and the ratios ≤ 2, θ_k + 2α + 2β ≤ (1 + 8/3)·π·sin 5°, about 1.004 rad.
constexpr double kNarrowBezierSegmentBound = (1 + 8.0 / 3) * kNarrowSegmentTurnBound;
// de Casteljau with slerp on (p0, p1, p2, p3), u in [0, 1].
Quat bezierPoint(const Quat& p0, const Quat& p1, const Quat& p2, const Quat& p3, double u);

// Squad (Shoemake 1987): slerp(slerp(q_i, q_{i+1}, u), slerp(s_i, s_{i+1}, u), 2u(1−u)) with
// every slerp as given (slerpAsGiven), and s_i = q_i·exp(−(log(q_i⁻¹q_{i+1}) + log(q_i⁻¹q_{i−1}))/4),
// keys sign-continuous, end keys using themselves as their missing neighbour. Repeated keys
// give a zero log, which exp maps back to the identity, never to a zero quaternion.
std::vector<Quat> squadControls(const std::vector<Quat>& keys);
Quat squadPoint(const Quat& q0, const Quat& s0, const Quat& s1, const Quat& q1, double u);

}  // namespace rotkey
