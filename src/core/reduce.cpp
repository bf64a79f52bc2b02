#include "rotkey/reduce.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rotkey/chord.hpp"
#include "rotkey/interpolate.hpp"
#include "rotkey/refine.hpp"

namespace rotkey {
namespace {

class Reducer {
 public:
  Reducer(const KeySequence& keys, const CheckPoints& checks, double tolerance)
      : keys_(keys), checks_(checks), tolerance_(tolerance) {}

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
      while (j > i + 1 && chordError(keys_, checks_, i, j, tolerance_) > tolerance_) --j;
      while (j + 1 < n && chordError(keys_, checks_, i, j + 1, tolerance_) <= tolerance_) ++j;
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
  double tolerance_;

  // A kept segment checked in full; if it fails, its worst dropped key goes back, recursively.
  void split(size_t i, size_t j, std::vector<size_t>& out) const {
    if (j > i + 1 && chordError(keys_, checks_, i, j, tolerance_) > tolerance_) {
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
  // A chord of nearly 180° is one whose direction players may disagree about: never keep one.
  if (angularDistance(keys.values[i], keys.values[j]) > kMaxSlerpSegmentRad) return std::numeric_limits<double>::infinity();
  const Chord chord(keys.values[i], keys.values[j], keys.times[i], keys.times[j]);
  const double stop = chordSquaredFromAngle(stop_above);
  double worst = 0;
  for (size_t k = i; k < j; ++k) {
    if (k > i) worst = std::max(worst, chordSquared(chord.at(keys.times[k]), keys.values[k]));
    for (size_t c = checks.begin[k]; c < checks.begin[k + 1]; ++c) {
      worst = std::max(worst, chordSquared(chord.at(checks.times[c]), checks.values[c]));
    }
    if (worst > stop) break;
  }
  return angleFromChordSquared(worst);
}

std::vector<size_t> reduceKeys(const KeySequence& keys, const CheckPoints& checks, double tolerance_rad) {
  return Reducer(keys, checks, tolerance_rad).reduce();
}

}  // namespace rotkey
