#include "rotkey/reduce.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rotkey/chord.hpp"
#include "rotkey/interpolate.hpp"
#include "rotkey/refine.hpp"

namespace rotkey {
namespace {

// The largest chordSquared between `chord` (from key i to key j) and the keys and check points
// between them, or the first that passes `stop`.
double worstChordSquared(const KeySequence& keys, const CheckPoints& checks, const Chord& chord, size_t i, size_t j, double stop) {
  double worst = 0;
  for (size_t k = i; k < j; ++k) {
    if (k > i) worst = std::max(worst, chordSquared(chord.at(keys.times[k]), keys.values[k]));
    for (size_t c = checks.begin[k]; c < checks.begin[k + 1]; ++c) {
      worst = std::max(worst, chordSquared(chord.at(checks.times[c]), checks.values[c]));
    }
    if (worst > stop) break;
  }
  return worst;
}

class Reducer {
 public:
  Reducer(const KeySequence& keys, const CheckPoints& checks, double tolerance)
      : keys_(keys), checks_(checks), limit_(chordSquaredFromAngle(tolerance)), path_(keys.times.size()) {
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
    if (tolerance < kMaxSlerpSegmentRad) quick_limit_ = std::sqrt(limit_) * (1 - 1e-9);
  }

  std::vector<size_t> reduce() const {
    const size_t n = keys_.times.size();
    if (n <= 2) {
      std::vector<size_t> all(n);
      for (size_t k = 0; k < n; ++k) all[k] = k;
      return all;
    }
    // reach[i]: the farthest key one chord from i reaches within tolerance. Reach rarely
    // shrinks from one key to the next, so each search starts at the previous reach.
    std::vector<size_t> reach(n, n - 1);
    size_t j = 1;
    for (size_t i = 0; i + 1 < n; ++i) {
      j = std::max(j, i + 1);
      while (j > i + 1 && !within(i, j)) --j;
      while (j + 1 < n && within(i, j + 1)) ++j;
      reach[i] = j;
    }
    // Fewest jumps from 0 to n − 1 (Jump Game II): from each kept key, take the candidate
    // within reach whose own reach is farthest, unless the end is within reach.
    std::vector<size_t> kept = {0};
    size_t at = 0;
    while (at < n - 1) {
      if (reach[at] >= n - 1) {
        at = n - 1;
      } else {
        size_t best = at + 1;
        for (size_t candidate = at + 1; candidate <= reach[at]; ++candidate) {
          if (reach[candidate] > reach[best]) best = candidate;
        }
        at = best;
      }
      kept.push_back(at);
    }
    std::vector<size_t> verified = {kept[0]};
    for (size_t s = 0; s + 1 < kept.size(); ++s) split(kept[s], kept[s + 1], verified);
    return verified;
  }

 private:
  const KeySequence& keys_;
  const CheckPoints& checks_;
  double limit_;              // the tolerance as a chordSquared
  std::vector<double> path_;  // path_[k]: the path's length from key 0 to key k
  double quick_limit_ = -1;   // the tolerance as a chord, a hair less; below 0: none

  // Whether the chord from key i to key j is within tolerance at every point between them.
  // A point p at path length s from key i and S − s from key j is, by the triangle
  // inequality, within min(s, S − s) ≤ S/2 of an end key, which is within |q_i q_j| of the
  // chord's point at p's time: holds and slow turns pass without a look at their points,
  // which would make the search quadratic in the length of a hold.
  bool within(size_t i, size_t j) const {
    const double bound = (path_[j] - path_[i]) / 2 + std::sqrt(chordSquared(keys_.values[i], keys_.values[j]));
    if (bound <= quick_limit_) return true;
    const Chord chord(keys_.values[i], keys_.values[j], keys_.times[i], keys_.times[j]);
    return chord.rotationAngle() <= kMaxSlerpSegmentRad && worstChordSquared(keys_, checks_, chord, i, j, limit_) <= limit_;
  }

  // A kept segment checked in full; if it fails, its worst dropped key goes back, recursively.
  void split(size_t i, size_t j, std::vector<size_t>& out) const {
    if (j > i + 1 && !within(i, j)) {
      const Chord chord(keys_.values[i], keys_.values[j], keys_.times[i], keys_.times[j]);
      size_t worst_key = i + 1;
      double worst = -1;
      for (size_t k = i + 1; k < j; ++k) {
        const double e = angularDistance(chord.at(keys_.times[k]), keys_.values[k]);
        if (e > worst) worst = e, worst_key = k;
      }
      split(i, worst_key, out);
      split(worst_key, j, out);
      return;
    }
    out.push_back(j);
  }
};

}  // namespace

double chordError(const KeySequence& keys, const CheckPoints& checks, size_t i, size_t j, double stop_above) {
  const Chord chord(keys.values[i], keys.values[j], keys.times[i], keys.times[j]);
  // A chord of nearly 180° is one whose direction players may disagree about: never keep one.
  if (chord.rotationAngle() > kMaxSlerpSegmentRad) return std::numeric_limits<double>::infinity();
  return angleFromChordSquared(worstChordSquared(keys, checks, chord, i, j, chordSquaredFromAngle(stop_above)));
}

std::vector<size_t> reduceKeys(const KeySequence& keys, const CheckPoints& checks, double tolerance_rad) {
  return Reducer(keys, checks, tolerance_rad).reduce();
}

}  // namespace rotkey
