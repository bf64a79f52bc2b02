// Inside src/core: resampling of translation, scale and weights tracks (resampleTrack).
#pragma once

#include <vector>

#include "rotkey/resample.hpp"

namespace rotkey {

// `track` (not a rotation) sampled on `grid` with its own interpolation (or step, for
// --method step), written linear or step; with compact storage a channel that holds still
// keeps its two ends; with options.tolerance_distance reduced within it. Measured when
// options.measure says so or a distance tolerance is given.
ResampledTrack resampleValues(const Track& track, const std::vector<double>& grid, const ResampleOptions& options);

}  // namespace rotkey
