#include "rotkey/platform/memory.hpp"
#include "rotkey/resample.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "rotkey/chain_check_points.hpp"
#include "rotkey/check_spacing.hpp"
#include "rotkey/chord.hpp"
#include "rotkey/hermite_fit.hpp"
#include "rotkey/key_snap.hpp"
#include "rotkey/number_format.hpp"
#include "rotkey/reduce.hpp"
#include "rotkey/refine.hpp"
#include "rotkey/slerp_chain.hpp"
#include "rotkey/snorm16.hpp"
#include "resample_values.hpp"

namespace rotkey {
namespace {

// Euler input keys nearer than this to gimbal lock get a note.
constexpr double kGimbalNoteRad = kPi / 180.0;  // 1 degree
// Sub-samples per output interval used to measure how far the curve turns inside it.
constexpr int kArcSamples = 8;
// Check points inside every output interval: at least this many, evenly spaced...
constexpr int kMinChecksPerInterval = 7;
// ...and enough that the curve turns at most this much between neighbouring ones (1.15°: two
// great-circle motions that far part by a factor 1 + 3e-5 at most between them), plus every
// input key inside the interval (where slerp and step curves have their corners), and more
// where the curve's acceleration says the error between them could exceed theirs by more than
// the slack (curveCheckPoints): the allowance, not the turn, is what sets the spacing.
constexpr double kMaxCheckSpacingRad = 0.02;
constexpr int kMaxChecksPerInterval = 512;
// Refinement and reduction aim this far inside the tolerance at the check points...
constexpr double kToleranceMargin = 0.97;
// ...and the curve between them may stray up to this fraction of it: the rest is headroom for
// the reduction, whose parabola and path bounds have let chords pass up to 0.6% beyond its
// limit on the benchmark's holds.
constexpr double kBetweenChecksEnd = 0.99;

// Slerp between keys is a chain of great-circle arcs: its length, and the largest error of a
// chord against it, are found at its corners (the input keys), not between them.
bool piecewiseGeodesic(CurveSampler& curve) {
  const Interpolation i = curve.interpolation();
  const Representation r = curve.track().format.representation;
  return i == Interpolation::kSlerp || i == Interpolation::kStep ||
         (i == Interpolation::kLinear && (r == Representation::kQuaternion || r == Representation::kMatrix));
}

// Slerp between keys, with no representation of its own in between.
bool isSlerpChain(CurveSampler& curve) {
  return curve.interpolation() == Interpolation::kSlerp ||
         (curve.interpolation() == Interpolation::kLinear && curve.track().parameters.empty());
}

// What glTF LINEAR playback of a track shows at increasing times (RotationCurve's slerp, to
// rounding): one great circle per segment, set up when a time first falls in it.
class SlerpPlayback {
 public:
  explicit SlerpPlayback(const Track& track) : times_(track.times), keys_(track.rotations) {}
  Quat at(double t) {
    const SegmentPosition p = locate(times_, t, &hint_);
    if (p.u == 0.0 || p.segment + 1 >= keys_.size()) return keys_[p.segment];
    if (!chord_ || chord_segment_ != p.segment) {
      chord_.emplace(keys_[p.segment], keys_[p.segment + 1], times_[p.segment], times_[p.segment + 1]);
      chord_segment_ = p.segment;
    }
    return chord_->at(t);
  }

 private:
  const std::vector<double>& times_;
  const std::vector<Quat>& keys_;
  size_t hint_ = 0;
  std::optional<Chord> chord_;
  size_t chord_segment_ = 0;
};

// std::lower_bound over the curve's key times, from its locate hint: the grid walks forward,
// so this is a step or two instead of a search of all keys.
size_t firstKeyFrom(CurveSampler& curve, double x) {
  const std::vector<double>& keys = curve.track().times;
  if (keys.empty() || x <= keys.front()) return 0;
  if (x > keys.back()) return keys.size();
  const size_t k = curve.locate(x).segment;
  return keys[k] == x ? k : k + 1;
}

// The input keys strictly inside (t0, t1), not counting those that snap to either end, as
// indices [begin, end), from p0 and p1, the positions (locate()) of t0 and t1: the keys after
// t0 and up to t1 are known from them, and only those that snap need a look.
std::pair<size_t, size_t> keyIndicesInside(const std::vector<double>& keys, double t0, SegmentPosition p0, double t1, SegmentPosition p1) {
  if (keys.empty()) return {0, 0};
  size_t begin = t0 < keys.front() ? 0 : p0.segment + 1, end = t1 > keys.front() ? p1.segment + 1 : 0;
  while (begin < end && keys[begin] <= t0 + keySnapSeconds(t0)) ++begin;
  while (end > begin && keys[end - 1] >= t1 - keySnapSeconds(t1)) --end;
  return {begin, std::max(begin, end)};
}

// The same as iterators, located from the curve's hint.
std::pair<std::vector<double>::const_iterator, std::vector<double>::const_iterator> keysInside(CurveSampler& curve, double t0, double t1) {
  const std::vector<double>& keys = curve.track().times;
  const auto [begin, end] = keyIndicesInside(keys, t0, curve.locate(t0), t1, curve.locate(t1));
  return {keys.begin() + static_cast<std::ptrdiff_t>(begin), keys.begin() + static_cast<std::ptrdiff_t>(end)};
}

// Whether an input key lies after t0 within its snap, and before t1 within its: such keys are
// corners of the curve with no check point of their own.
std::pair<bool, bool> keysSnapInside(CurveSampler& curve, double t0, double t1) {
  const std::vector<double>& keys = curve.track().times;
  const auto after_t0 = std::upper_bound(keys.begin(), keys.end(), t0);
  const auto from_t1 = std::lower_bound(after_t0, keys.end(), t1);
  return {after_t0 != from_t1 && *after_t0 <= t0 + keySnapSeconds(t0), after_t0 != from_t1 && *(from_t1 - 1) >= t1 - keySnapSeconds(t1)};
}

// The curve at t0 + (t1 − t0)·j/kArcSamples for j = 1 .. kArcSamples, into `samples`, and the
// length of the path through q0 (the curve at t0) and them: arcLength of a curve that is not a
// chain of arcs.
double sampledArcLength(CurveSampler& curve, double t0, const Quat& q0, double t1, Quat (&samples)[kArcSamples]) {
  double arc = 0;
  const Quat* previous = &q0;
  for (int j = 1; j <= kArcSamples; ++j) {
    samples[j - 1] = curve.at(t0 + (t1 - t0) * j / kArcSamples);
    // angularDistance by the chord: a polynomial and a root instead of an arctangent.
    arc += std::sqrt(squaredAngleFromChordSquared(chordSquared(*previous, samples[j - 1])));
    previous = &samples[j - 1];
  }
  return arc;
}

double arcLength(CurveSampler& curve, double t0, double t1) {
  const Quat start = curve.at(t0);
  if (piecewiseGeodesic(curve)) {
    double arc = 0;
    Quat previous = start;
    const auto [first, last] = keysInside(curve, t0, t1);
    for (auto it = first; it != last; ++it) {
      const Quat q = curve.at(*it);
      arc += angularDistance(previous, q);
      previous = q;
    }
    return arc + angularDistance(previous, curve.at(t1));
  }
  Quat samples[kArcSamples];
  return sampledArcLength(curve, t0, start, t1, samples);
}

// The segments from t0's to t1's (their positions), [first, end): t1 on key k, after t0's
// segment, does not enter segment k.
inline size_t segmentsEnd(SegmentPosition first, SegmentPosition last) {
  return last.u == 0 && last.segment > first.segment ? last.segment : last.segment + 1;
}

// The sum of the turn bounds of the segments from `first` to `last` (the positions of t0 and t1),
// or a partial sum once it reaches kMaxSlerpSegmentRad.
inline double segmentTurnBounds(CurveSampler& curve, SegmentPosition first, SegmentPosition last) {
  const size_t end = segmentsEnd(first, last);
  double bound = 0;
  for (size_t k = first.segment; k < end && bound < kMaxSlerpSegmentRad; ++k) bound += curve.segmentTurnBound(k);
  return bound;
}

// Whether those segments turn less than kMaxSlerpSegmentRad, known from their keys' widths
// alone (RotationCurve::narrowSegmentsTurnLess): most intervals, without a bound each.
inline bool narrowTurnsLess(CurveSampler& curve, SegmentPosition first, SegmentPosition last) {
  return curve.narrowSegmentsTurnLess(first.segment, segmentsEnd(first, last), kMaxSlerpSegmentRad);
}

// Whether the curve turns kMaxSlerpSegmentRad or more within (t0, t1). Cheap bounds first:
// almost every interval of real motion turns by a few degrees.
bool turnsTooFar(CurveSampler& curve, double t0, double t1) {
  if (piecewiseGeodesic(curve)) {
    double bound = 0;
    Quat previous = curve.at(t0);
    const auto [first, last] = keysInside(curve, t0, t1);
    for (auto it = first; it != last; ++it) {
      const Quat q = curve.at(*it);
      bound += angularDistanceUpperBound(previous, q);
      previous = q;
    }
    bound += angularDistanceUpperBound(previous, curve.at(t1));
    if (bound < kMaxSlerpSegmentRad) return false;
  } else if (segmentTurnBounds(curve, curve.locate(t0), curve.locate(t1)) < kMaxSlerpSegmentRad) {
    return false;
  }
  return arcLength(curve, t0, t1) >= kMaxSlerpSegmentRad;
}

// The check points strictly inside (t0, t1) of a curve that is not a slerp chain, sorted, with
// the curve's values there, appended to `times` and `values`; q0 and q1 are the curve at t0 and
// t1. Returns how much farther than at its points and ends a chord can be from the curve
// between them (an R⁴ distance, CheckSpacing). A chain of arcs (linear matrix keys, steps) is
// checked at its corners and the middle of every arc (two constant-speed great-circle
// motions part by an amount that is, to second order, linear in time on each arc, so the
// largest error is at an arc's end): 0. Other curves are checked at kMinChecksPerInterval
// points or more (no more than kMaxCheckSpacingRad of turn apart), every input key, and the
// middle of every segment between keys that has no other point; where that leaves more than
// `slack` between them, at as many more evenly spaced points as bring it below (up to
// kMaxChecksPerInterval). Step curves are not checked at their own keys: there they jump, and
// a grid time one rounding step away is no error. Out of line: inlined into checkPoints, it
// made GCC split the slerp chains' path of checkPoints in two (3% more instructions with a
// tolerance).
[[gnu::noinline]] double curveCheckPoints(CurveSampler& curve, double t0, const Quat& q0, double t1, const Quat& q1, double slack,
                                          std::vector<double>& times, std::vector<Quat>& values) {
  // Not a structured binding: place() below captures them, which C++17 does not allow of one.
  const auto inside = keysInside(curve, t0, t1);
  const auto first = inside.first, last = inside.second;
  const auto add = [&](double t, const Quat& q) {
    times.push_back(t);
    values.push_back(q);
  };
  if (piecewiseGeodesic(curve)) {
    double previous = t0;
    for (auto it = first; it != last; ++it) {
      const double middle = 0.5 * (previous + *it);
      add(middle, curve.at(middle));
      if (curve.interpolation() != Interpolation::kStep) add(*it, curve.at(*it));
      previous = *it;
    }
    const double middle = 0.5 * (previous + t1);
    add(middle, curve.at(middle));
    return 0;
  }
  Quat samples[kArcSamples];
  const double arc = sampledArcLength(curve, t0, q0, t1, samples);
  const size_t begin = times.size();
  // Which points are input keys, where the curve may turn a corner (Euler lerp does).
  thread_local std::vector<unsigned char> bends;
  bends.clear();
  const std::pair<bool, bool> snaps_inside = keysSnapInside(curve, t0, t1);
  // Evenly spaced points merged with the input keys inside, and the middle of a segment between
  // keys that holds none: the curve is smooth between keys, and the second differences that
  // estimate its acceleration then see every segment from inside. Where count + 1 is a
  // multiple of kArcSamples, every (count + 1) / kArcSamples-th point is one of the arc's
  // samples (the same time, by the same expression): at kArcSamples − 1 points, most intervals
  // of smooth motion, half the curve's evaluations.
  const auto place = [&](int count) {
    const int stride = (count + 1) % kArcSamples == 0 ? (count + 1) / kArcSamples : 0;
    auto key = first;
    double segment_start = t0;
    bool segment_has_point = false;
    const auto add_middle = [&](double end) {
      const double middle = 0.5 * (segment_start + end);
      add(middle, curve.at(middle));
      bends.push_back(0);
    };
    const auto add_key = [&](double k) {
      if (!segment_has_point) add_middle(k);
      add(k, curve.at(k));
      bends.push_back(1);
      segment_start = k;
      segment_has_point = false;
    };
    for (int j = 1; j <= count; ++j) {
      const bool sampled = stride != 0 && j % stride == 0;
      const double t = sampled ? t0 + (t1 - t0) * (j / stride) / kArcSamples : t0 + (t1 - t0) * j / (count + 1);
      for (; key != last && *key < t; ++key) add_key(*key);
      add(t, sampled ? samples[j / stride - 1] : curve.at(t));
      bends.push_back(0);
      segment_has_point = true;
    }
    for (; key != last; ++key) add_key(*key);
    if (!segment_has_point) add_middle(t1);
    // A key that snaps to an end is a corner between it and its neighbour.
    if (snaps_inside.first) bends.front() = 1;
    if (snaps_inside.second) bends.back() = 1;
  };
  const auto spacing = [&](double known_acceleration) {
    return checkSpacing(t0, q0, times.data() + begin, values.data() + begin, bends.data(), times.size() - begin, t1, q1, known_acceleration);
  };
  // Up to the next count that reuses the arc's samples: up to kArcSamples − 1 more points, and
  // kArcSamples fewer evaluations.
  const auto reusing = [](int count) { return std::min(kMaxChecksPerInterval, (count + kArcSamples) / kArcSamples * kArcSamples - 1); };
  const int count = reusing(std::min(kMaxChecksPerInterval, std::max(kMinChecksPerInterval, static_cast<int>(std::ceil(arc / kMaxCheckSpacingRad)))));
  place(count);
  const CheckSpacing first_try = spacing(0);
  if (first_try.excess <= slack || count == kMaxChecksPerInterval) return first_try.excess;
  // The excess goes with the square of the spacing; a tenth more points for the keys' uneven
  // places among them.
  const double denser = std::ceil((count + 1) * 1.1 * std::sqrt(first_try.excess / slack));
  times.resize(begin);
  values.resize(begin);
  bends.clear();
  place(reusing(static_cast<int>(std::min<double>(kMaxChecksPerInterval, denser))));
  return spacing(first_try.acceleration).excess;
}

// The check points strictly inside (t0, t1) with the curve's values there, appended to `times`
// and `values` (curveCheckPoints, or ChainPoints for slerp chains); p0, q0 and p1, q1 are the
// positions (locate()) and values of the curve at t0 and t1. Returns an upper bound of the
// angle the curve turns within (t0, t1) where the points give one for free, or +inf; *excess
// is curveCheckPoints' (0 for slerp chains), the points placed to keep it within `slack`.
//
// On a slerp chain the corners are the keys strictly inside. Keys that snap to t0 but come
// after it (or to t1, before it) are corners too, without points of their own, like every key
// that snaps: the arcs with points start at the last of them (end at the first), and the short
// arcs beyond add to the turn only.
double checkPoints(CurveSampler& curve, double t0, SegmentPosition p0, const Quat& q0, double t1, SegmentPosition p1, const Quat& q1,
                   double unchecked_arc_squared, double slack, double* excess, std::vector<double>& times, std::vector<Quat>& values) {
  const std::vector<double>& key_times = curve.track().times;
  if (!isSlerpChain(curve) || key_times.empty()) {
    *excess = curveCheckPoints(curve, t0, q0, t1, q1, slack, times, values);
    return std::numeric_limits<double>::infinity();
  }
  *excess = 0;
  const std::vector<Quat>& keys = curve.keys();
  const size_t after_t0 = key_times[p0.segment] > t0 ? p0.segment : p0.segment + 1;  // the first key after t0
  const size_t from_t1 = key_times[p1.segment] >= t1 ? p1.segment : p1.segment + 1;  // the first key at t1 or later
  // The keys with points, [begin, end): where the snaps of t0 and t1 overlap, none. Mostly no
  // key snaps to either end from inside, and all of them have points.
  size_t begin = after_t0, end = from_t1;
  if (after_t0 < from_t1 && !(key_times[after_t0] > t0 + keySnapSeconds(t0) && key_times[from_t1 - 1] < t1 - keySnapSeconds(t1))) {
    const auto [inside_begin, inside_end] = keyIndicesInside(key_times, t0, p0, t1, p1);
    begin = std::min(inside_begin, from_t1);
    end = std::max(begin, std::min(inside_end, from_t1));
  }
  ChainPoints points(t0, q0, unchecked_arc_squared, times, values);
  for (size_t k = after_t0; k < begin; ++k) points.toSnappedKey(key_times[k], keys[k]);
  for (size_t k = begin; k < end; ++k) points.toKey(key_times[k], keys[k]);
  if (end < from_t1) {
    points.toArcEnd(key_times[end], keys[end]);
    for (size_t k = end + 1; k < from_t1; ++k) points.toSnappedKey(key_times[k], keys[k]);
    points.toEndPastSnappedKeys(q1);
  } else {
    points.toArcEnd(t1, q1);
  }
  return points.turnBound();
}

// The position (locate()) of the time sampleGrid samples for time t, from t's own position
// `at_t`, without a search: the first key at or after t − keySnapSeconds(t) is at most one after
// t's segment, and before it only where keys are within a snap of each other.
SegmentPosition samplePositionAt(const std::vector<double>& keys, double t, SegmentPosition at_t) {
  if (keys.empty()) return at_t;
  const double from = t - keySnapSeconds(t);
  size_t first = at_t.segment;
  if (keys[first] < from) {
    ++first;
  } else {
    while (first > 0 && keys[first - 1] >= from) --first;
  }
  return snapToKey(keys, first, t) == t ? at_t : SegmentPosition{first, 0.0};
}

// The positions of increasing times among the keys, as locate() and sampleGrid find them, from
// one walk over the keys instead of a search for each question.
class GridWalk {
 public:
  explicit GridWalk(const std::vector<double>& keys) : keys_(keys) {}
  // locate(keys, t).
  SegmentPosition position(double t) {
    const size_t n = keys_.size();
    if (n < 2 || !(t > keys_.front())) return {0, 0.0};
    if (t >= keys_.back()) return {n - 1, 0.0};
    const size_t k = firstAfter(t) - 1;
    if (t == keys_[k]) return {k, 0.0};  // what the division gives, without it: grids often fall on keys
    return {k, (t - keys_[k]) / (keys_[k + 1] - keys_[k])};
  }
  // The position of the time sampleGrid samples for grid time t, whose own position is `at_t`.
  SegmentPosition samplePosition(double t, SegmentPosition at_t) const { return samplePositionAt(keys_, t, at_t); }

 private:
  // std::upper_bound, from where the last question left it.
  size_t firstAfter(double x) {
    while (after_ > 0 && keys_[after_ - 1] > x) --after_;
    while (after_ < keys_.size() && keys_[after_] <= x) ++after_;
    return after_;
  }

  const std::vector<double>& keys_;
  size_t after_ = 0;
};

// The intended curve at a grid time, its key found from the curve's locate hint.
Quat sampleGrid(CurveSampler& curve, double t) {
  return curve.at(snapToKey(curve.track().times, firstKeyFrom(curve, t - keySnapSeconds(t)), t));
}

// sampleGrid(curve, t) from t's position (locate()), without a search.
Quat sampleGridAt(CurveSampler& curve, double t, SegmentPosition at_t) {
  if (curve.track().times.empty()) return curve.at(t);  // the curve's only key
  const SegmentPosition sample = samplePositionAt(curve.track().times, t, at_t);
  return curve.atSegment(sample.segment, sample.u);
}

// Where appendSplit cuts (t0, t1): the middle, or for a chain of arcs the input key (a corner)
// nearest the middle. A corner is where such a curve needs a key, and its time is one the
// input could store: a midpoint rounded to float32 next to a fast turn misses the corner by
// enough to leave the tolerance unmet.
double splitTime(CurveSampler& curve, double t0, double t1) {
  const double middle = t0 + (t1 - t0) / 2;
  if (!piecewiseGeodesic(curve)) return middle;
  const auto [first, last] = keysInside(curve, t0, t1);
  if (first == last) return middle;
  const auto after = std::lower_bound(first, last, middle);
  if (after == first) return *first;
  if (after == last) return *(last - 1);
  return *after - middle < middle - *(after - 1) ? *after : *(after - 1);
}

// Appends q at time t as the next key, its sign matched to the last one (inline: the resample
// loops call it once a sample, and GCC would otherwise leave it a call).
inline void appendKey(double t, const Quat& q, KeySequence& out) {
  out.times.push_back(t);
  out.values.push_back(matchSign(out.values.back(), q));
}

// Appends the intended curve at grid time t as the next key.
void appendSample(CurveSampler& curve, double t, KeySequence& out) { appendKey(t, sampleGrid(curve, t), out); }

// Appends keys for (t0, t1], splitting where `needs_split` says so.
template <typename NeedsSplit>
void appendSplit(CurveSampler& curve, double t0, double t1, KeySequence& out, int depth, bool float32_times,
                 const NeedsSplit& needs_split) {
  if (depth < 40 && t1 - t0 > kMinRefineSeconds && needs_split(t0, t1)) {
    double tm = splitTime(curve, t0, t1);
    if (float32_times) tm = static_cast<float>(tm);
    if (tm > t0 && tm < t1) {
      appendSplit(curve, t0, tm, out, depth + 1, float32_times, needs_split);
      appendSplit(curve, tm, t1, out, depth + 1, float32_times, needs_split);
      return;
    }
  }
  appendSample(curve, t1, out);
}

// A note about input keys near gimbal lock, for Euler-like tracks: their quaternions are exact,
// but the user may want to know where the clip's own angles were ill-conditioned.
void noteGimbalLock(const Track& track, const std::vector<Quat>& keys, ResampleReport& report) {
  if (track.format.representation != Representation::kEuler && track.format.representation != Representation::kHeadingPitchRoll) return;
  double nearest = kPi;
  for (size_t k = 0; k < track.keyCount(); ++k) {
    double p[3];
    nearest = std::min(nearest, parametersFromQuat(track.format, keys[k], nullptr, p));
  }
  if (nearest < kGimbalNoteRad) {
    report.notes.push_back("an input key is " + formatNumberShort(nearest * 180 / kPi) + " deg from gimbal lock in its Euler order");
  }
}

Interpolation interpolationOf(std::optional<Interpolation> method, const Track& track) { return method.value_or(track.interpolation); }

// The report's sign flips, and for short-path methods a warning about keys half a turn apart:
// from the pass that made the curve's signs continuous.
void reportSigns(const Track& track, CurveSampler& curve, std::optional<Interpolation> method, ResampleReport& report) {
  const SignReport& signs = curve.signReport();
  report.sign_flips_fixed = signs.flips;
  const Interpolation interpolation = interpolationOf(method, track);
  const bool short_path = interpolation == Interpolation::kSlerp || interpolation == Interpolation::kNlerp;
  if (short_path && signs.first_half_turn < curve.keys().size()) {
    report.warnings.push_back("keys " + std::to_string(signs.first_half_turn) + " and " + std::to_string(signs.first_half_turn + 1) +
                              " are 180 deg apart: the direction of the short path between them is undefined");
  }
}

}  // namespace

void roundToFloat32(std::vector<double>& times) {
  for (double& t : times) t = static_cast<float>(t);
}

double uniformGridSize(double first, double last, double fps) { return std::floor((last - first) * fps + 1e-9) + 2; }

std::vector<double> uniformGrid(double first, double last, double fps) {
  std::vector<double> grid;
  const double span = (last - first) * fps;
  const size_t steps = static_cast<size_t>(std::floor(span + 1e-9));
  grid.reserve(steps + 2);
  for (size_t k = 0; k <= steps; ++k) grid.push_back(first + static_cast<double>(k) / fps);
  if (last - grid.back() > kGridMergeSeconds) {
    grid.push_back(last);
  } else {
    grid.back() = last;
  }
  if (grid.size() >= 2 && !(grid.back() > grid[grid.size() - 2])) grid.pop_back();
  return grid;
}

namespace {

// The passes of resampleRotations, in order: sample the grid into dense keys (step keys, the
// slerp chain, any other curve, or any curve refined to a tolerance), gather the check points
// of the dense intervals, reduce the dense keys within the tolerance, and measure what glTF
// plays against the intended curve.

// The check points the tolerance refinement accepted, in order, for the intervals it accepted
// (output segments): the measurement needs the same points again.
struct AcceptedChecks {
  std::vector<AcceptedInterval> intervals;
  std::vector<double> times;
  std::vector<Quat> values;
};

// How check points are placed: checkPoints' arcs with a chord squared up to
// `unchecked_arc_squared` get no middle point (with a tolerance, their ends bound them), and
// curveCheckPoints keeps its allowance between points within `slack` (an R⁴ distance).
struct CheckPlacement {
  double unchecked_arc_squared;
  double slack;
};

CheckPlacement checkPlacement(const ResampleOptions& options) {
  const double unchecked_arc = options.tolerance_rad ? longestArcWithoutMiddleCheck(*options.tolerance_rad) : -1;
  // With a tolerance, the allowance runs from kToleranceMargin to kBetweenChecksEnd of it;
  // measuring only, it is kMeasureSlackRad.
  const double slack = options.tolerance_rad ? std::sqrt(chordSquaredFromAngle(*options.tolerance_rad * kBetweenChecksEnd)) -
                                                   std::sqrt(chordSquaredFromAngle(*options.tolerance_rad * kToleranceMargin))
                                             : std::sqrt(chordSquaredFromAngle(kMeasureSlackRad));
  return {unchecked_arc < 0 ? -1 : unchecked_arc * unchecked_arc, slack};
}

// Step keys: a key at each grid time and, with a tolerance, at every input key inside the grid
// too: a step curve changes only there, and a grid alone would hold each old value until the
// next grid time.
void sampleStepKeys(CurveSampler& curve, const std::vector<double>& grid, const ResampleOptions& options, KeySequence& dense) {
  const std::vector<double>& key_times = curve.track().times;
  size_t key = options.tolerance_rad ? firstKeyFrom(curve, grid[0]) : key_times.size();
  for (size_t k = 1; k < grid.size(); ++k) {
    for (; key < key_times.size() && key_times[key] < grid[k]; ++key) {
      const double t = options.float32_times ? static_cast<double>(static_cast<float>(key_times[key])) : key_times[key];
      if (t > dense.times.back() && t < grid[k]) appendSample(curve, t, dense);
    }
    appendSample(curve, grid[k], dense);
  }
}

// glTF plays each segment on the short path: a curve turning 180° or more between two keys
// would be played the other way round, so such segments are split.
auto tooWide(CurveSampler& curve) {
  return [&curve](double t0, double t1) { return turnsTooFar(curve, t0, t1); };
}

// A slerp chain without a tolerance, in one pass; only an interval that may turn too far takes
// the general path.
void sampleSlerpChain(CurveSampler& curve, const std::vector<double>& grid, const ResampleOptions& options, KeySequence& dense,
                      ResampleReport& report) {
  const auto too_wide = tooWide(curve);
  SlerpChain chain(curve.track().times, curve.keys(), &curve.signReport().wide_segments);
  chain.at(grid[0]);
  // Whether the last key appended has the keys' own sign, as the chain's samples have. Then a
  // sample the chain reaches turning less than 179° (mayTurn() false: its bound is an upper
  // bound) is less than 90° from it on the unit sphere of quaternions, their dot product
  // positive: matchSign would keep it, so it is appended as it is. A split may have left its
  // last key negated (an interval it could not split below 179°).
  bool keys_sign = true;
  for (size_t k = 1; k < grid.size(); ++k) {
    const Quat q = chain.at(grid[k]);
    const bool may_turn = chain.mayTurn(kMaxSlerpSegmentRad);
    if (may_turn && too_wide(grid[k - 1], grid[k])) {
      ++report.segments_split;
      appendSplit(curve, grid[k - 1], grid[k], dense, 0, options.float32_times, too_wide);
      keys_sign = false;
    } else if (!may_turn && keys_sign) {
      dense.times.push_back(grid[k]);
      dense.values.push_back(q);
    } else {
      appendKey(grid[k], q, dense);
      keys_sign = dense.values.back() == q;
    }
  }
}

// Any other curve without a tolerance, in one pass too: the turn bounds of the segments each
// interval overlaps (a bound for any curve, and where turnsTooFar starts for those that are
// not chains of arcs) and the sample, from one walk over the keys; only an interval the bound
// does not clear asks turnsTooFar.
void sampleCurve(CurveSampler& curve, const std::vector<double>& grid, const ResampleOptions& options, KeySequence& dense,
                 ResampleReport& report) {
  const auto too_wide = tooWide(curve);
  const std::vector<double>& keys = curve.track().times;
  GridWalk walk(keys);
  SegmentPosition previous = walk.position(grid[0]);
  for (size_t k = 1; k < grid.size(); ++k) {
    const double t = grid[k];
    // Grids often fall on keys: a time on an inner key after the last position, with no other
    // key within its snap before it, is that key's position and samples it, as the walk would
    // find.
    size_t j = previous.segment + 1;
    while (j + 1 < keys.size() && keys[j] < t) ++j;
    platform::prefetchAfter(curve.keys(), j);
    const bool on_key = j + 1 < keys.size() && keys[j] == t && keys[j - 1] < t - keySnapSeconds(t);
    const SegmentPosition p = on_key ? SegmentPosition{j, 0.0} : walk.position(t);
    const bool wide = !narrowTurnsLess(curve, previous, p) && segmentTurnBounds(curve, previous, p) >= kMaxSlerpSegmentRad && too_wide(grid[k - 1], t);
    previous = p;
    if (wide) {
      ++report.segments_split;
      appendSplit(curve, grid[k - 1], t, dense, 0, options.float32_times, too_wide);
      continue;
    }
    const SegmentPosition sample = on_key ? p : walk.samplePosition(t, p);
    appendKey(t, curve.atSegment(sample.segment, sample.u), dense);
  }
}

// Any curve refined to a tolerance: the same walk, and every interval's chord checked at its
// check points; an interval whose chord strays, or that turns too far, is split. The points of
// the intervals accepted are kept (`accepted`), with the largest allowance between them.
class ToleranceRefinement {
 public:
  ToleranceRefinement(CurveSampler& curve, const ResampleOptions& options, CheckPlacement placement, AcceptedChecks& accepted)
      : curve_(curve),
        options_(options),
        placement_(placement),
        limit_(chordSquaredFromAngle(*options.tolerance_rad * kToleranceMargin)),
        accepted_(accepted) {}

  void sample(const std::vector<double>& grid, KeySequence& dense, ResampleReport& report) {
    const auto too_far = [this](double t0, double t1) {
      bool wide;
      return needsSplit(t0, curve_.locate(t0), t1, curve_.locate(t1), &wide);
    };
    GridWalk walk(curve_.track().times);
    SegmentPosition previous = walk.position(grid[0]);
    std::optional<ChainIntervals> chain;
    if (isSlerpChain(curve_)) chain.emplace(curve_, limit_, placement_.unchecked_arc_squared);
    bool previous_stale = false;  // after an interval ChainIntervals accepted
    for (size_t k = 1; k < grid.size(); ++k) {
      // The start is where the last interval ended, as needsSplit() would take it.
      if (chain && end_time_ == grid[k - 1]) {
        const size_t next = chain->acceptRun(grid, k, &end_value_, accepted_.times, accepted_.values, accepted_.intervals, dense);
        if (next > k) {
          end_time_ = grid[next - 1];
          previous_stale = true;
          k = next;
          if (k == grid.size()) break;
        }
      }
      if (previous_stale) previous = walk.position(grid[k - 1]);
      previous_stale = false;
      const SegmentPosition p = walk.position(grid[k]);
      bool wide;
      const bool split = needsSplit(grid[k - 1], previous, grid[k], p, &wide);
      if (wide) ++report.segments_split;
      previous = p;
      if (!split) {
        // What appendSplit does once too_far says no, without asking again; needsSplit() found
        // the curve at grid[k] already, unless the sample snaps to a key.
        const SegmentPosition sample = walk.samplePosition(grid[k], p);
        const bool found = end_time_ == grid[k] && sample.segment == p.segment && sample.u == p.u;
        appendKey(grid[k], found ? end_value_ : curve_.atSegment(sample.segment, sample.u), dense);
      } else {
        appendSplit(curve_, grid[k - 1], grid[k], dense, 0, options_.float32_times, too_far);
      }
    }
  }

  // The largest allowance between check points of the intervals accepted.
  double excess() const { return excess_; }

 private:
  // Whether (t0, t1) must be split because the curve turns too far within it (then *wide) or
  // the chord strays from the curve at a check point; if not, its points are kept. Check
  // points come first: on a slerp chain they bound the turn too.
  bool needsSplit(double t0, SegmentPosition p0, double t1, SegmentPosition p1, bool* wide) {
    // The chord runs between the keys as they will be played: sampleGrid's, which take an input
    // key's value within its snap (on a fast turn, a cut one float32 step from a key is past the
    // margin from it).
    const Quat start = t0 == end_time_ ? end_value_ : sampleGridAt(curve_, t0, p0);
    end_time_ = t1;
    end_value_ = sampleGridAt(curve_, t1, p1);
    const size_t begin = accepted_.times.size();
    double interval_excess;
    const double turn = checkPoints(curve_, t0, p0, start, t1, p1, end_value_, placement_.unchecked_arc_squared, placement_.slack,
                                    &interval_excess, accepted_.times, accepted_.values);
    *wide = turn >= kMaxSlerpSegmentRad && segmentTurnBounds(curve_, p0, p1) >= kMaxSlerpSegmentRad && turnsTooFar(curve_, t0, t1);
    if (!*wide && interval_excess <= placement_.slack) {
      const Chord chord(start, end_value_, t0, t1);
      size_t c = begin;
      while (c < accepted_.times.size() && chordSquared(chord.at(accepted_.times[c]), accepted_.values[c]) <= limit_) ++c;
      if (c == accepted_.times.size()) {
        accepted_.intervals.push_back({t0, t1, begin});
        excess_ = std::max(excess_, interval_excess);
        return false;
      }
    }
    accepted_.times.resize(begin);
    accepted_.values.resize(begin);
    return true;
  }

  CurveSampler& curve_;
  const ResampleOptions& options_;
  const CheckPlacement placement_;
  const double limit_;  // the chord squared of the tolerance's margin
  AcceptedChecks& accepted_;
  // The curve at the end of the last interval needsSplit() was asked about, where the next one
  // mostly starts.
  double end_time_ = std::numeric_limits<double>::quiet_NaN();
  Quat end_value_;
  double excess_ = 0;
};

// The check points of every interval of `dense`, as CheckPoints: the accepted intervals' own
// (usually all of them, in order), the others' placed again. *excess grows to the largest
// allowance of the intervals placed here.
CheckPoints gatherCheckPoints(CurveSampler& curve, const KeySequence& dense, AcceptedChecks&& accepted, CheckPlacement placement,
                              double* excess) {
  CheckPoints checks;
  bool all_accepted = accepted.intervals.size() + 1 == dense.times.size();
  for (size_t k = 0; all_accepted && k < accepted.intervals.size(); ++k) {
    all_accepted = accepted.intervals[k].t0 == dense.times[k] && accepted.intervals[k].t1 == dense.times[k + 1];
  }
  if (all_accepted) {
    checks.begin.reserve(accepted.intervals.size() + 1);
    for (const auto& interval : accepted.intervals) checks.begin.push_back(interval.begin);
    checks.begin.push_back(accepted.times.size());
    checks.times = std::move(accepted.times);
    checks.values = std::move(accepted.values);
    return checks;
  }
  // Where a split interval was refined, most points are still the accepted ones.
  checks.begin.reserve(dense.times.size());
  checks.times.reserve(accepted.times.size());
  checks.values.reserve(accepted.values.size());
  size_t next_accepted = 0;
  for (size_t k = 0; k < dense.times.size(); ++k) {
    checks.begin.push_back(checks.times.size());
    if (k + 1 == dense.times.size()) break;
    if (next_accepted < accepted.intervals.size() && accepted.intervals[next_accepted].t0 == dense.times[k] &&
        accepted.intervals[next_accepted].t1 == dense.times[k + 1]) {
      const size_t begin = accepted.intervals[next_accepted].begin;
      const size_t end = ++next_accepted < accepted.intervals.size() ? accepted.intervals[next_accepted].begin : accepted.times.size();
      checks.times.insert(checks.times.end(), accepted.times.begin() + static_cast<std::ptrdiff_t>(begin), accepted.times.begin() + static_cast<std::ptrdiff_t>(end));
      checks.values.insert(checks.values.end(), accepted.values.begin() + static_cast<std::ptrdiff_t>(begin), accepted.values.begin() + static_cast<std::ptrdiff_t>(end));
      continue;
    }
    const double t0 = dense.times[k], t1 = dense.times[k + 1];
    const SegmentPosition p0 = curve.locate(t0), p1 = curve.locate(t1);
    double interval_excess;
    checkPoints(curve, t0, p0, curve.atSegment(p0.segment, p0.u), t1, p1, curve.atSegment(p1.segment, p1.u), placement.unchecked_arc_squared,
                placement.slack, &interval_excess, checks.times, checks.values);
    *excess = std::max(*excess, interval_excess);
  }
  return checks;
}

// The dense step keys to keep: a key within tolerance of the last kept one changes nothing
// worth a key.
std::vector<size_t> keptStepKeys(const KeySequence& dense, double tolerance_rad) {
  std::vector<size_t> kept;
  for (size_t k = 0; k < dense.times.size(); ++k) {
    if (k == 0 || k + 1 == dense.times.size() || angularDistance(dense.values[k], dense.values[kept.back()]) > tolerance_rad) {
      kept.push_back(k);
    }
  }
  return kept;
}

// What a measurement sums: the largest error, and the squares of all over `points`.
struct ErrorSums {
  double max_rad = 0;
  double sum_squared = 0;
  size_t points = 0;
};

// The reduce pass: the dense keys kept within the tolerance; without one, all of them (`dense`
// stays whole when `measuring` needs it). `errors` is set where the reduction measured what
// slerp through the kept keys shows at every point (not measuring: enough of them to warn).
KeySequence reducedKeys(KeySequence& dense, const CheckPoints& checks, const ResampleOptions& options, bool step, bool measuring,
                        std::optional<ErrorSums>* errors) {
  if (!options.tolerance_rad) return measuring ? dense : std::move(dense);
  std::vector<size_t> kept;
  if (step) {
    kept = keptStepKeys(dense, *options.tolerance_rad);
  } else {
    Reduction reduction = reduceKeys(dense, checks, *options.tolerance_rad * kToleranceMargin, options.measure);
    kept = std::move(reduction.kept);
    // The points it keeps are on the curve: every point was measured.
    *errors = ErrorSums{reduction.max_error_rad, reduction.sum_squared_error, dense.times.size() + checks.times.size()};
  }
  KeySequence keys;
  keys.times.reserve(kept.size());
  keys.values.reserve(kept.size());
  for (size_t k : kept) {
    keys.times.push_back(dense.times[k]);
    keys.values.push_back(dense.values[k]);
  }
  return keys;
}

// The measure pass: what glTF playback of `result` (step or slerp keys) shows, against the
// intended curve at every dense key and every check point.
ErrorSums measurePlayback(const Track& result, const KeySequence& dense, const CheckPoints& checks) {
  ErrorSums errors;
  const bool slerp_played = result.interpolation == Interpolation::kSlerp;
  std::optional<RotationCurve> played_curve;  // a curve copies the keys: only for step keys
  std::optional<CurveSampler> played;
  if (!slerp_played) played.emplace(played_curve.emplace(result));
  SlerpPlayback played_slerp(result);
  const auto measure = [&](double t, const Quat& intended_value) {
    const double e = angleFromChordSquared(chordSquared(slerp_played ? played_slerp.at(t) : played->at(t), intended_value));
    errors.max_rad = std::max(errors.max_rad, e);
    errors.sum_squared += e * e;
    ++errors.points;
  };
  for (size_t k = 0; k < dense.times.size(); ++k) measure(dense.times[k], dense.values[k]);
  for (size_t c = 0; c < checks.times.size(); ++c) measure(checks.times[c], checks.values[c]);
  return errors;
}

// The precision a track's rotations are stored at, and how far a stored key can be from its
// own: the largest offset among (up to 256 of) the input keys at that precision, with half of it
// again for keys elsewhere on the sphere (an allowance for choosing the keys; the report
// measures the stored keys themselves).
struct StoragePlan {
  int precision = 0;  // 0: float32
  double allowance_rad = 0;
  std::map<int, double> sampled_offsets;  // of the sampled keys, at each precision tried
};

StoragePlan planStorage(const ResampleOptions& options, const std::vector<Quat>& keys) {
  if (!options.storage || options.storage->precisions.empty()) return {};
  const RotationStorage& storage = *options.storage;
  // At most 256 keys, spread over the track: the storage's error hardly depends on the key.
  const size_t step = std::max<size_t>(1, keys.size() / 256);
  std::vector<Quat> sample, decoded;
  for (size_t k = 0; k < keys.size(); k += step) sample.push_back(quatNormalize(keys[k]));
  StoragePlan plan;
  const auto allowance = [&](int precision) {
    storage.decoded(sample, precision, decoded);
    double worst = 0;
    for (size_t k = 0; k < sample.size(); ++k) worst = std::max(worst, angularDistance(quatNormalize(decoded[k]), sample[k]));
    plan.sampled_offsets[precision] = worst;
    return 1.5 * worst;
  };
  for (size_t p = 0; options.tolerance_rad && p + 1 < storage.precisions.size(); ++p) {
    const double a = allowance(storage.precisions[p]);
    if (a > 0.25 * *options.tolerance_rad) continue;
    plan.precision = storage.precisions[p], plan.allowance_rad = a;
    return plan;
  }
  plan.precision = storage.precisions.back();  // the finest
  plan.allowance_rad = allowance(plan.precision);
  return plan;
}

// What a player shows of `keys` stored at `precision`: decoded and normalised, and how far the
// farthest is from its own.
struct StoredPlayback {
  Track played;
  double offset = 0;
};
StoredPlayback storedPlayback(const Track& keys, const RotationStorage& storage, int precision) {
  StoredPlayback out{keys, 0};
  std::vector<Quat>& played = out.played.rotations;
  for (Quat& q : played) q = quatNormalize(q);
  const std::vector<Quat> units = played;
  storage.decoded(units, precision, played);
  double farthest = 0;  // as a squared chord, which grows with the angle
  for (size_t k = 0; k < played.size(); ++k) {
    // A storage may negate a key (meshopt's QUATERNION filter keeps its largest component
    // positive); glTF players take the short way between neighbours, which is this sign's.
    played[k] = matchSign(units[k], quatNormalize(played[k]));
    farthest = std::max(farthest, chordSquared(played[k], units[k]));
  }
  out.offset = angleFromChordSquared(farthest);
  return out;
}

// measurePlayback for stored keys. A stored key is off its own by up to `offset`, and between
// two neighbouring points that offset can grow the error past theirs by a third-order term, at
// most θ²/8 of it over an arc of θ between them (docs/numerics.md): the largest error at a point
// and the largest such term bound the error everywhere.
ErrorSums measureStoredPlayback(const StoredPlayback& stored, const KeySequence& dense, const CheckPoints& checks) {
  const Track& played = stored.played;
  const double offset = stored.offset;
  ErrorSums errors;
  std::optional<RotationCurve> played_curve;
  std::optional<CurveSampler> step_played;
  const bool slerp_played = played.interpolation == Interpolation::kSlerp;
  if (!slerp_played) step_played.emplace(played_curve.emplace(played));
  SlerpPlayback played_slerp(played);
  // Each gap's bound is at most the largest error at a point plus the largest gap's term: the
  // points are compared as squared chords, and only the largest becomes an angle.
  double largest_chord_squared = 0, largest_arc_squared = 0;
  const Quat* previous = nullptr;
  const auto measure = [&](double t, const Quat& intended) {
    const double c = chordSquared(slerp_played ? played_slerp.at(t) : step_played->at(t), intended);
    errors.sum_squared += squaredAngleFromChordSquared(c);
    ++errors.points;
    largest_chord_squared = std::max(largest_chord_squared, c);
    if (previous != nullptr) {
      const double arc = angularDistanceUpperBound(*previous, intended);
      largest_arc_squared = std::max(largest_arc_squared, arc * arc);
    }
    previous = &intended;
  };
  // The points in time order, a dense key before a check point at its time: both lists are
  // sorted (check points interval by interval), and merged as they are walked.
  assert(std::is_sorted(checks.times.begin(), checks.times.end()));
  for (size_t k = 0, c = 0; k < dense.times.size() || c < checks.times.size();) {
    if (c == checks.times.size() || (k < dense.times.size() && dense.times[k] <= checks.times[c])) {
      measure(dense.times[k], dense.values[k]);
      ++k;
    } else {
      measure(checks.times[c], checks.values[c]);
      ++c;
    }
  }
  errors.max_rad = angleFromChordSquared(largest_chord_squared) + offset * largest_arc_squared / 8;
  return errors;
}

// How much farther than its keys' the playback of keys each moved (by the same small angle) can
// move: slerp over an arc of φ (a rotation angle) moves at most 1/cos(φ/4) as far as its ends
// (docs/numerics.md); step keys, as far.
double slerpGrowth(const Track& keys) {
  if (keys.interpolation != Interpolation::kSlerp) return 1;
  double largest = 0;  // squared chord of the longest arc
  for (size_t k = 1; k < keys.rotations.size(); ++k) largest = std::max(largest, chordSquared(keys.rotations[k - 1], keys.rotations[k]));
  return 1 / std::cos(angleFromChordSquared(largest) / 4);
}

// The largest error between check points, from the largest at them: a chord strays from the
// curve by at most `excess` more between them than at them.
double withExcess(double max_rad, double excess) {
  if (excess <= 0) return max_rad;
  const double chord = std::sqrt(chordSquaredFromAngle(max_rad)) + excess;
  return angleFromChordSquared(chord * chord);
}

// A track like `shape` with the keys from time `from` through `to` of `times` and `rotations`.
Track keysBetween(const Track& shape, const std::vector<double>& times, const std::vector<Quat>& rotations, double from, double to) {
  Track out = emptyLike(shape);
  const auto begin = std::lower_bound(times.begin(), times.end(), from), end = std::upper_bound(times.begin(), times.end(), to);
  out.times.assign(begin, end);
  out.rotations.assign(rotations.begin() + (begin - times.begin()), rotations.begin() + (end - times.begin()));
  return out;
}

// Compact storage: when reduction keeps most keys, every key at a coarser precision can store in
// fewer bytes (and shares the grid's times with the other channels): the reduced keys in
// `result` are replaced by all of `dense`, at the coarsest precision whose playback stays within
// `tolerance`, if RotationStorage::stored_bytes says that is smaller. Sizes are compared over
// the span of at most kSizeWindowKeys dense keys in the middle of the track, which tells the
// bytes a second of either takes, so that a long track is not encoded whole at each precision.
constexpr double kEveryKeyWorthTrying = 0.4;  // of the dense keys kept: below, reduction wins
constexpr size_t kSizeWindowKeys = 2048;
// `sampled_offsets`: StoragePlan's; a precision whose sampled keys are off by more than the
// tolerance is not tried (the storage's error hardly depends on the key).
void keepEveryKeyIfSmaller(const KeySequence& dense, const CheckPoints& checks, const std::vector<double>& grid, double excess, double tolerance,
                           const RotationStorage& storage, const std::map<int, double>& sampled_offsets, Track& result, ResampleReport& report) {
  if (result.keyCount() <= 2 || static_cast<double>(result.keyCount()) < kEveryKeyWorthTrying * static_cast<double>(dense.times.size())) return;
  const bool own_times = dense.times != grid;
  const size_t window = std::min(kSizeWindowKeys, dense.times.size()), first = (dense.times.size() - window) / 2;
  const double from = dense.times[first], to = dense.times[first + window - 1];
  const Track every_window = keysBetween(result, dense.times, dense.values, from, to);
  const size_t reduced_bytes =
      storage.stored_bytes(keysBetween(result, result.times, result.rotations, from, to), report.storage_precision, result.times != grid);
  for (int precision : storage.precisions) {
    if (precision > report.storage_precision) break;
    if (auto it = sampled_offsets.find(precision); it != sampled_offsets.end() && it->second > tolerance) continue;
    if (storedPlayback(every_window, storage, precision).offset > tolerance) continue;
    if (storage.stored_bytes(every_window, precision, own_times) >= reduced_bytes) break;  // finer ones are no smaller
    Track every = emptyLike(result);
    every.times = dense.times;
    every.rotations = dense.values;
    const StoredPlayback stored = storedPlayback(every, storage, precision);
    if (stored.offset > tolerance) continue;
    const ErrorSums errors = measureStoredPlayback(stored, dense, checks);
    const double max_rad = withExcess(errors.max_rad, excess);
    if (max_rad > tolerance) continue;
    report.storage_precision = precision;
    report.max_error_rad = max_rad;
    report.rms_error_rad = errors.points ? std::sqrt(errors.sum_squared / errors.points) : 0;
    result = std::move(every);
    return;
  }
}

// CUBICSPLINE output (ResampleOptions::cubic_spline): the dense keys with the curve's tangents,
// reduced within the tolerance by fitHermite and measured by its bound.
void fitCubicSpline(CurveSampler& curve, const KeySequence& dense, const CheckPoints& checks, double excess, CheckPlacement placement,
                    const ResampleOptions& options, const Track& track, ResampledTrack& out) {
  HermiteFitOptions fit_options;
  fit_options.tolerance_rad = options.tolerance_rad.value_or(0);
  fit_options.arcs_between_points = piecewiseGeodesic(curve);
  fit_options.curve_excess = excess;
  fit_options.slack = placement.slack;
  fit_options.float32 = options.float32_times;
  fit_options.measure = options.measure;
  HermiteFit fit = fitHermite(curve, dense, checks, fit_options);
  Track& result = out.track;
  result = resampledTrackWithoutKeys(track, options);
  result.times = std::move(fit.times);
  result.rotations = std::move(fit.values);
  result.rotation_in_tangents = std::move(fit.in_tangents);
  result.rotation_out_tangents = std::move(fit.out_tangents);
  ResampleReport& report = out.report;
  report.keys_out = result.keyCount();
  report.candidate_keys = dense.times.size();
  if (options.tolerance_rad && fit.max_error_rad > *options.tolerance_rad) report.unmet_error_rad = fit.max_error_rad;
  if (options.measure) report.max_error_rad = fit.max_error_rad, report.rms_error_rad = fit.rms_error_rad;
}

// `rotations`: the track's (its own are not read).
// `continuous_signs`: see resampleTrack.
ResampledTrack resampleRotations(const Track& track, std::vector<Quat> rotations, const std::vector<double>& grid, const ResampleOptions& requested,
                                 std::optional<SignReport> continuous_signs = std::nullopt) {
  // Stored keys may each be off the curve: the keys are chosen within what the storage leaves
  // of the tolerance, and the playback of the stored keys is measured.
  ResampleOptions options = requested;
  // CUBICSPLINE rotations are stored as float32 whatever the storage: their tangents are per
  // second, beyond what normalised integers hold.
  const bool cubic = requested.cubic_spline && interpolationOf(requested.method, track) != Interpolation::kStep;
  if (cubic) options.storage.reset();
  const StoragePlan storage = planStorage(options, rotations);
  if (requested.tolerance_rad && storage.precision != 0) {
    options.tolerance_rad = std::max(*requested.tolerance_rad - 2 * storage.allowance_rad, 0.5 * *requested.tolerance_rad);
  }
  ResampledTrack out;
  ResampleReport& report = out.report;
  report.keys_in = track.keyCount();
  noteGimbalLock(track, rotations, report);  // sign-blind
  const Interpolation interpolation = interpolationOf(options.method, track);
  const RotationCurve intended = continuous_signs ? RotationCurve(track, interpolation, std::move(rotations), std::move(*continuous_signs))
                                                  : RotationCurve(track, interpolation, std::move(rotations));
  CurveSampler curve(intended);
  reportSigns(track, curve, options.method, report);

  const bool step = curve.interpolation() == Interpolation::kStep;
  const CheckPlacement placement = checkPlacement(options);
  double excess = 0;  // the largest allowance between check points, accepted or measured
  AcceptedChecks accepted;
  // A grid key each, and room for the keys of split intervals: growing would copy them all.
  const size_t dense_capacity = grid.size() + grid.size() / 16;
  if (options.tolerance_rad && !step) {
    // checkPoints' count: a slerp chain's is one per interval and two per key inside one,
    // another curve's at least kMinChecksPerInterval an interval.
    const size_t expected = isSlerpChain(curve) ? grid.size() + 2 * curve.keys().size() : (kMinChecksPerInterval + 1) * grid.size();
    accepted.times.reserve(expected);
    accepted.values.reserve(expected);
    accepted.intervals.reserve(dense_capacity);
  }

  // Sample.
  KeySequence dense;
  dense.times.reserve(dense_capacity);
  dense.values.reserve(dense_capacity);
  dense.times.push_back(grid[0]);
  dense.values.push_back(sampleGrid(curve, grid[0]));
  if (step) {
    sampleStepKeys(curve, grid, options, dense);
  } else if (!options.tolerance_rad && isSlerpChain(curve)) {
    sampleSlerpChain(curve, grid, options, dense, report);
  } else if (!options.tolerance_rad) {
    sampleCurve(curve, grid, options, dense, report);
  } else {
    ToleranceRefinement refinement(curve, options, placement, accepted);
    refinement.sample(grid, dense, report);
    excess = refinement.excess();
  }

  // Gather the check points.
  const bool measuring = options.measure || options.tolerance_rad.has_value();
  CheckPoints checks;
  if (measuring || (options.cubic_spline && !step)) checks = gatherCheckPoints(curve, dense, std::move(accepted), placement, &excess);
  if (options.cubic_spline && !step) {
    fitCubicSpline(curve, dense, checks, excess, placement, options, track, out);
    return out;
  }

  // Reduce.
  std::optional<ErrorSums> errors;  // where the reduction measured them
  KeySequence keys = reducedKeys(dense, checks, options, step, measuring, &errors);

  // Measure: what a glTF player will show, against the intended curve at every dense key and
  // every check point.
  Track result = resampledTrackWithoutKeys(track, options);  // step or slerp, as `step` says
  result.times = std::move(keys.times);
  result.rotations = std::move(keys.values);
  if (storage.precision != 0) report.storage_precision = storage.precision;
  std::optional<double> bound;  // of the stored keys' playback, where it is all that is needed
  if (storage.precision != 0 && measuring) {
    const StoredPlayback stored = storedPlayback(result, *options.storage, storage.precision);
    // Not reported, the error only has to be within the tolerance: the reduction's bound, grown
    // by the stored keys' offset, says so at the cost of the keys alone, and measuring is left
    // for where it does not.
    if (!options.measure && errors && requested.tolerance_rad) {
      const double grown = withExcess(errors->max_rad, excess) + stored.offset * slerpGrowth(stored.played);
      if (grown <= *requested.tolerance_rad) bound = grown;
    }
    if (!bound) errors = measureStoredPlayback(stored, dense, checks);
  }
  if (measuring && !errors) errors = measurePlayback(result, dense, checks);
  if (bound) {
    report.max_error_rad = *bound;
  } else if (errors) {
    report.max_error_rad = withExcess(errors->max_rad, excess);
    report.rms_error_rad = errors->points ? std::sqrt(errors->sum_squared / errors->points) : 0;
  }
  if (requested.tolerance_rad && storage.precision != 0 && options.storage->stored_bytes) {
    keepEveryKeyIfSmaller(dense, checks, grid, excess, *requested.tolerance_rad, *options.storage, storage.sampled_offsets, result, report);
  }
  if (requested.tolerance_rad && report.max_error_rad > *requested.tolerance_rad) report.unmet_error_rad = report.max_error_rad;
  if (!options.measure) report.max_error_rad = report.rms_error_rad = 0;  // only the warning asked
  report.keys_out = result.keyCount();
  out.track = std::move(result);
  return out;
}

}  // namespace

Track resampledTrackWithoutKeys(const Track& track, const ResampleOptions& options) {
  Track shape = emptyLike(track);
  const std::optional<Interpolation> method = options.method;
  if (track.path == Path::kRotation) {
    shape.format = RotationFormat{Representation::kQuaternion, {}};
    const Interpolation played = options.cubic_spline ? Interpolation::kCubicSpline : Interpolation::kSlerp;
    shape.interpolation = interpolationOf(method, track) == Interpolation::kStep ? Interpolation::kStep : played;
  } else {
    // Values are sampled with their own interpolation and written linear; step stays step.
    const bool step = method == Interpolation::kStep || track.interpolation == Interpolation::kStep;
    const bool cubic = options.cubic_spline && options.tolerance_distance && track.path != Path::kWeights;
    shape.interpolation = step ? Interpolation::kStep : cubic ? Interpolation::kCubicSpline : Interpolation::kLinear;
  }
  return shape;
}

ResampledTrack resampleTrack(const Track& track, const std::vector<double>& grid, const ResampleOptions& options) {
  if (track.path != Path::kRotation) return resampleValues(track, grid, options);
  return resampleRotations(track, track.rotations, grid, options);
}

ResampledTrack resampleTrack(Track&& track, const std::vector<double>& grid, const ResampleOptions& options, std::optional<SignReport> continuous_signs) {
  if (track.path != Path::kRotation) return resampleValues(track, grid, options);
  std::vector<Quat> keys = std::move(track.rotations);
  track.rotations.clear();
  return resampleRotations(track, std::move(keys), grid, options, std::move(continuous_signs));
}

}  // namespace rotkey
