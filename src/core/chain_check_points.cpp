#include "rotkey/chain_check_points.hpp"

#include "rotkey/chord.hpp"
#include "rotkey/interpolate.hpp"
#include "rotkey/key_snap.hpp"
#include "rotkey/platform/memory.hpp"
#include "rotkey/refine.hpp"

namespace rotkey {

bool ChainIntervals::accept(double t0, const Quat& start, double t1, std::vector<double>& times, std::vector<Quat>& values, Quat* end) {
  const std::vector<double>& key_times = curve_.track().times;
  const std::vector<Quat>& keys = curve_.keys();
  const size_t n = key_times.size();
  while (after_t0_ < n && key_times[after_t0_] <= t0) ++after_t0_;
  size_t from_t1 = after_t0_;  // the first key at t1 or later
  while (from_t1 < n && key_times[from_t1] < t1) ++from_t1;
  // t0 and t1 within the keys, the keys inside (and the one before t1, when there are none)
  // clear of t1's snap, the first inside clear of t0's, and the key at t1 on it or clear.
  if (after_t0_ == 0 || from_t1 == n) return false;
  platform::prefetchAfter(keys, from_t1);
  const double snap1 = keySnapSeconds(t1);
  if (!(key_times[from_t1 - 1] < t1 - snap1) || !(key_times[from_t1] == t1 || key_times[from_t1] > t1 + snap1)) return false;
  if (after_t0_ < from_t1 && !(key_times[after_t0_] > t0 + keySnapSeconds(t0))) return false;
  // The curve at t1 as GridWalk::position and RotationCurve::atSegment find it.
  const size_t before_t1 = from_t1 - 1;
  *end = key_times[from_t1] == t1 ? keys[from_t1]
                                  : curve_.atSegment(before_t1, (t1 - key_times[before_t1]) / (key_times[from_t1] - key_times[before_t1]));
  const size_t begin = times.size();
  ChainPoints points(t0, start, unchecked_arc_squared_, times, values);
  for (size_t k = after_t0_; k < from_t1; ++k) points.toKey(key_times[k], keys[k]);
  points.toArcEnd(t1, *end);
  bool within = points.turnsLessThan(kMaxSlerpSegmentRad);
  if (within && !lineKeepsWithin(start, *end, t0, t1, times, values, begin, points)) {
    const Chord chord(start, *end, t0, t1);
    for (size_t c = begin; within && c < times.size(); ++c) within = chordSquared(chord.at(times[c]), values[c]) <= limit_;
  }
  if (!within) {
    times.resize(begin);
    values.resize(begin);
  }
  return within;
}

size_t ChainIntervals::acceptRun(const std::vector<double>& grid, size_t k, Quat* start, std::vector<double>& times, std::vector<Quat>& values,
                                 std::vector<AcceptedInterval>& intervals, KeySequence& keys) {
  for (; k < grid.size(); ++k) {
    const size_t begin = times.size();
    Quat end;
    if (!accept(grid[k - 1], *start, grid[k], times, values, &end)) break;
    intervals.push_back({grid[k - 1], grid[k], begin});
    *start = end;
    keys.times.push_back(grid[k]);
    keys.values.push_back(matchSign(keys.values.back(), end));
  }
  return k;
}

bool ChainIntervals::lineKeepsWithin(const Quat& start, const Quat& end, double t0, double t1, const std::vector<double>& times, const std::vector<Quat>& values,
                                     size_t begin, const ChainPoints& points) const {
  const ChordLine line(start, end, t0, t1);
  if (!line.usable()) return false;
  // The common interval, one corner and no middles: the corner's distances from the ends are
  // the chords of the two arcs.
  if (points.arcs() == 2 && times.size() == begin + 1) {
    return line.withinByDistances(times[begin], points.firstChordSquared(), points.lastChordSquared(), line_limit_);
  }
  for (size_t c = begin; c < times.size(); ++c) {
    if (!line.within(times[c], values[c], line_limit_)) return false;
  }
  return true;
}

}  // namespace rotkey
