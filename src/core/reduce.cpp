#include "rotkey/reduce.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rotkey/chord.hpp"
#include "rotkey/interpolate.hpp"
#include "rotkey/refine.hpp"

namespace rotkey {
namespace {

// A chord (from key i to key j) against the keys and check points between them, as far as
// the scan went: it stops after the first interval whose worst point passes `stop`.
struct ChordScan {
  double worst = 0;        // the largest chordSquared
  double sum_squared = 0;  // of the angles, if summed
};

template <bool kSum>
ChordScan scanChord(const KeySequence& keys, const CheckPoints& checks, const Chord& chord, size_t i, size_t j, double stop) {
  ChordScan scan;
  const auto add = [&scan](double chord_squared) {
    scan.worst = std::max(scan.worst, chord_squared);
    if constexpr (kSum) scan.sum_squared += squaredAngleFromChordSquared(chord_squared);
  };
  for (size_t k = i; k < j; ++k) {
    if (k > i) add(chordSquared(chord.at(keys.times[k]), keys.values[k]));
    for (size_t c = checks.begin[k]; c < checks.begin[k + 1]; ++c) add(chordSquared(chord.at(checks.times[c]), checks.values[c]));
    if (scan.worst > stop) break;
  }
  return scan;
}

class Reducer {
 public:
  Reducer(const KeySequence& keys, const CheckPoints& checks, double tolerance, bool measure)
      : keys_(keys),
        checks_(checks),
        limit_(chordSquaredFromAngle(tolerance)),
        limit_distance_(std::sqrt(limit_)),
        measure_(measure),
        path_(keys.times.size()) {
    // The length of the path through every key and check point in order, as chords (the
    // sign-matched distance in 4-D, a metric on rotations), from key 0 to each key.
    for (size_t k = 0; k + 1 < keys.times.size(); ++k) {
      double length = 0;
      const Quat* previous = &keys.values[k];
      for (size_t c = checks.begin[k]; c < checks.begin[k + 1]; ++c) {
        length += std::sqrt(chordSquared(*previous, checks.values[c]));
        previous = &checks.values[c];
      }
      path_[k + 1] = path_[k] + length + std::sqrt(chordSquared(*previous, keys.values[k + 1]));
    }
    // Beyond 179° a chord is refused whatever its error, which the quick bound does not ask.
    if (tolerance < kMaxSlerpSegmentRad) quick_limit_ = limit_distance_ * (1 - 1e-9);
  }

  Reduction reduce() {
    const size_t n = keys_.times.size();
    Reduction out;
    if (n == 0) return out;
    out.kept = {0};
    double worst = 0;
    size_t length = 1;  // the last chord's, in keys
    for (size_t at = 0; at + 1 < n; at = out.kept.back()) {
      const size_t j = farthestReach(at, length);
      out.kept.push_back(j);
      // The search's last full look was usually at this chord; where it was not (one interval,
      // or a chord the quick bound passed), it is looked at now. Not measuring, a chord the
      // quick bound passes needs no look: its bound is within the tolerance (holds, whose
      // chords are long, are most of the looks).
      if (!(last_pass_.i == at && last_pass_.j == j)) {
        if (!measure_ && quickPasses(at, j)) continue;
        last_pass_ = {at, j, scan(chordFrom(at, j), at, j, std::numeric_limits<double>::infinity())};
      }
      worst = std::max(worst, last_pass_.scan.worst);
      out.sum_squared_error += last_pass_.scan.sum_squared;
    }
    out.max_error_rad = angleFromChordSquared(worst);
    return out;
  }

 private:
  // Greedy: from each kept key, the farthest key one chord reaches. The search starts at the
  // last chord's length, which is usually within a key of this one's (two chords looked at),
  // and gallops from there, then bisects: a long reach costs its logarithm in chords, not its
  // length. Reach is not quite monotone (a chord that fails can have a longer one that passes),
  // so this is a reach, not always the farthest; every chord it returns was checked. A chord of
  // one interval is within tolerance: the refinement made it so.
  size_t farthestReach(size_t at, size_t& length) {
    const size_t n = keys_.times.size();
    size_t good, bad;  // within(at, good); bad == n, or !within(at, bad)
    const size_t start = std::min(n - 1, at + length);
    if (start == at + 1 || within(at, start)) {
      good = start, bad = n;
      for (size_t step = 1; good + 1 < n; step *= 2) {
        const size_t next = std::min(n - 1, good + step);
        if (!within(at, next)) {
          bad = next;
          break;
        }
        good = next;
      }
    } else {
      bad = start;
      for (size_t step = 1;; step *= 2) {
        const size_t next = bad - std::min(step, bad - at - 1);
        if (next == at + 1 || within(at, next)) {
          good = next;
          break;
        }
        bad = next;
      }
    }
    while (bad < n && bad - good > 1) {
      const size_t middle = good + (bad - good) / 2;
      (within(at, middle) ? good : bad) = middle;
    }
    length = good - at;
    return good;
  }

  const KeySequence& keys_;
  const CheckPoints& checks_;
  double limit_;              // the tolerance as a chordSquared
  double limit_distance_;     // and as a chord
  bool measure_;              // sum the errors of the kept chords and look at every one
  std::vector<double> path_;  // path_[k]: the path's length from key 0 to key k
  double quick_limit_ = -1;   // the tolerance as a chord, a hair less; below 0: none
  struct {
    size_t i = 0, j = 0;  // none yet: no chord ends where it starts
    ChordScan scan;
  } last_pass_;  // the last chord within() looked at in full and passed

  Chord chordFrom(size_t i, size_t j) const { return Chord(keys_.values[i], keys_.values[j], keys_.times[i], keys_.times[j]); }
  ChordScan scan(const Chord& chord, size_t i, size_t j, double stop) const {
    return measure_ ? scanChord<true>(keys_, checks_, chord, i, j, stop) : scanChord<false>(keys_, checks_, chord, i, j, stop);
  }

  // A point p at path length s from key i and S − s from key j is, by the triangle
  // inequality, within min(s, S − s) ≤ S/2 of an end key, which is within |q_i q_j| of the
  // chord's point at p's time: holds and slow turns pass without a look at their points,
  // which would make the search quadratic in the length of a hold.
  bool quickPasses(size_t i, size_t j) const {
    const double half_path = (path_[j] - path_[i]) / 2;
    // Mostly the path alone is too long, and the root is not needed.
    return half_path <= quick_limit_ && half_path + std::sqrt(chordSquared(keys_.values[i], keys_.values[j])) <= quick_limit_;
  }

  // Whether ChordParabola decides the chord from key i to key j: kWithin at every point, or
  // kBeyond at one (a hair past the limit either way, beyond the rounding of a Chord's scan, so
  // that the scan would say the same). The parabola costs a few multiply-adds a point, a Chord's
  // set-up and polynomials several times that.
  enum class Decided { kWithin, kBeyond, kNot };
  Decided parabolaDecides(size_t i, size_t j) const {
    const ChordParabola parabola(keys_.values[i], keys_.values[j], keys_.times[i], keys_.times[j]);
    if (!parabola.usable()) return Decided::kNot;
    const double inside = limit_distance_ * (1 - 1e-9) - parabola.bound(), beyond = limit_distance_ * (1 + 1e-9) + parabola.bound();
    if (inside < 0) return Decided::kNot;
    const double inside_squared = inside * inside, beyond_squared = beyond * beyond;
    bool all_within = true;
    // Whether the point is beyond; beyond 1.9 its chordSquared may be the distance to −q.
    const auto beyond_at = [&](double t, const Quat& q) {
      const double d = parabola.distanceSquared(t, q);
      all_within = all_within && d <= inside_squared;
      return d > beyond_squared && d <= 1.9;
    };
    for (size_t k = i; k < j; ++k) {
      if (k > i && beyond_at(keys_.times[k], keys_.values[k])) return Decided::kBeyond;
      for (size_t c = checks_.begin[k]; c < checks_.begin[k + 1]; ++c) {
        if (beyond_at(checks_.times[c], checks_.values[c])) return Decided::kBeyond;
      }
    }
    return all_within ? Decided::kWithin : Decided::kNot;
  }

  // Whether the chord from key i to key j is within tolerance at every point between them.
  // Measuring, a chord within is scanned for its errors.
  bool within(size_t i, size_t j) {
    if (quickPasses(i, j)) return true;
    const Decided decided = parabolaDecides(i, j);
    if (decided == Decided::kBeyond) return false;
    if (decided == Decided::kWithin && !measure_) {
      last_pass_ = {i, j, ChordScan{}};
      return true;
    }
    const Chord chord = chordFrom(i, j);
    if (chord.turnsMoreThan(kMaxSlerpSegmentRad)) return false;
    const ChordScan looked = scan(chord, i, j, limit_);
    if (looked.worst > limit_) return false;
    last_pass_ = {i, j, looked};
    return true;
  }
};

}  // namespace

double chordError(const KeySequence& keys, const CheckPoints& checks, size_t i, size_t j, double stop_above) {
  const Chord chord(keys.values[i], keys.values[j], keys.times[i], keys.times[j]);
  // A chord of nearly 180° is one whose direction players may disagree about: never keep one.
  if (chord.rotationAngle() > kMaxSlerpSegmentRad) return std::numeric_limits<double>::infinity();
  return angleFromChordSquared(scanChord<false>(keys, checks, chord, i, j, chordSquaredFromAngle(stop_above)).worst);
}

Reduction reduceKeys(const KeySequence& keys, const CheckPoints& checks, double tolerance_rad, bool measure) {
  return Reducer(keys, checks, tolerance_rad, measure).reduce();
}

}  // namespace rotkey
