// How far the playback of one translation, scale or weights track strays from another's: the
// error resample reports for channels that are not rotations, in the channels' own units.
#pragma once

#include "rotkey/track.hpp"

namespace rotkey {

struct DistanceError {
  double max = 0;  // the largest Euclidean distance at any instant: never below the truth
  double rms = 0;  // over the ends and middles of the pieces below
};

// `played` against `intended`, two tracks of one path and width (not rotations), each played
// as its interpolation says (step, linear, cubicspline; end values hold outside their keys),
// over the span of both. Between consecutive times of either track both are polynomials:
// where neither is cubic their difference is affine and its largest distance is at an end;
// where one is, each component's extremum is found from its derivative's roots and the bound is
// the length of the vector of those. Cost: O(keys of both).
DistanceError valueDistance(const Track& played, const Track& intended);

}  // namespace rotkey
