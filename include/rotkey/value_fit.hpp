// glTF CUBICSPLINE translation, scale and weights keys: Hermite segments with the intended
// curve's own tangents, reduced within a distance of it at every instant.
#pragma once

#include "rotkey/track.hpp"

namespace rotkey {

// Makes `keys` (values sampled from `intended` at its times, which lie within intended's span)
// a CUBICSPLINE track: each key's in- and out-tangents are intended's one-sided derivatives
// there (a corner of a linear curve keeps both sides; zero before the first key and after the
// last), and keys are removed while each Hermite segment stays within `tolerance` of intended
// (valueDistance, exact): from each kept key the farthest reach, by doubling and then
// halving; an interval no segment of the curve's tangents plays within it takes the chord's
// slope at both ends, and plays as LINEAR would. `float32`: segments are checked with values
// and tangents as glTF stores them.
// Preconditions: intended is not step; both have intended's width. Cost: O(keys × log keys)
// segment checks, each O(keys of both inside it).
void fitValueHermite(const Track& intended, double tolerance, bool float32, Track& keys);

}  // namespace rotkey
