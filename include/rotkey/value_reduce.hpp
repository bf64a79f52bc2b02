// Keyframe reduction for translation, scale and weights keys (vectors of `width` numbers)
// within a distance, for LINEAR or STEP playback.
#pragma once

#include <cstddef>
#include <vector>

namespace rotkey {

// Indices of keys (times strictly increasing, `width` values a key) such that playing only
// them stays within `tolerance` (Euclidean distance) of playing them all, at every instant:
// LINEAR (`step` false): each kept segment is compared with the keys inside it, where the
// difference of two polylines is largest; STEP: a key is dropped while it is within the
// tolerance of the kept key before it. First and last keys are always kept. From each kept
// key the farthest reach is searched by doubling and then halving the step, so every kept
// segment is checked and the cost is O(keys × log keys) for a long still stretch.
std::vector<size_t> reduceValueKeys(const std::vector<double>& times, const std::vector<double>& values, int width, double tolerance, bool step);

}  // namespace rotkey
