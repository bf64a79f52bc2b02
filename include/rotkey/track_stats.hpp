// Facts about a track's keys that inspect reports and resample warns about.
#pragma once

#include "rotkey/track.hpp"

namespace rotkey {

struct TrackStats {
  int sign_flips = 0;   // neighbouring rotation keys with a negative dot product
  int half_turns = 0;   // neighbouring rotation keys 179° or more apart (direction ambiguous)
  // Euler-like tracks: the nearest any key comes to gimbal lock, radians; +inf otherwise.
  double min_gimbal_distance_rad;
};

TrackStats trackStats(const Track& track);

}  // namespace rotkey
