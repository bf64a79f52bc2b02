#include "rotkey/track_stats.hpp"

#include <algorithm>
#include <limits>

#include "rotkey/interpolate.hpp"
#include "rotkey/refine.hpp"

namespace rotkey {

TrackStats trackStats(const Track& track) {
  TrackStats stats;
  stats.min_gimbal_distance_rad = std::numeric_limits<double>::infinity();
  if (track.path != Path::kRotation) return stats;
  stats.sign_flips = signReport(track.rotations).flips;
  for (size_t k = 1; k < track.rotations.size(); ++k) {
    if (angularDistance(track.rotations[k - 1], track.rotations[k]) >= kMaxSlerpSegmentRad) ++stats.half_turns;
  }
  const Representation r = track.format.representation;
  if (r == Representation::kEuler || r == Representation::kHeadingPitchRoll) {
    double p[3];
    for (const Quat& q : track.rotations) {
      stats.min_gimbal_distance_rad = std::min(stats.min_gimbal_distance_rad, parametersFromQuat(track.format, q, nullptr, p));
    }
  }
  return stats;
}

}  // namespace rotkey
