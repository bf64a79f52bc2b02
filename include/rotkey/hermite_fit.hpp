// glTF CUBICSPLINE rotations fitted to an intended curve: keys with in- and out-tangents whose
// playback by the specification (Hermite per component, then normalised) stays within a
// tolerance of the curve at every instant, not only at the points it was checked at.
#pragma once

#include <cstddef>
#include <vector>

#include "rotkey/playback.hpp"
#include "rotkey/reduce.hpp"

namespace rotkey {

// What the fit may assume of the curve between neighbouring points (keys and check points in
// time order): on a chain of arcs (slerp keys, with a point at every corner) it is one
// constant-speed great-circle arc, whose second derivative is its speed squared; elsewhere
// `curve_excess` bounds h²/8 · sup|c''| between any two neighbours h apart (check_spacing.hpp).
struct HermiteFitOptions {
  double tolerance_rad = 0;  // 0: keep every key
  bool arcs_between_points = false;
  double curve_excess = 0;
  // Without a tolerance, gaps between points are halved (at points of the curve) until the
  // bound between them exceeds theirs by at most this much (R⁴); with one, until it is within.
  double slack = 0;
  bool float32 = false;  // values and tangents are stored (and played) as float32
  bool measure = true;   // the RMS is wanted (without it, HermiteFit::rms_error_rad is 0)
};

struct HermiteFit {
  std::vector<double> times;
  std::vector<Quat> values, in_tangents, out_tangents;
  // Playback against the curve: the largest angle, never below the truth at any instant (the
  // error at every point, grown by the bound of how far it can grow between neighbours), and
  // the RMS over the points.
  double max_error_rad = 0;
  double rms_error_rad = 0;
};

// CUBICSPLINE keys for `curve` from `keys` (on it, sign-continuous, times strictly increasing,
// with `checks` between them). Each key's tangents are the curve's one-sided derivatives there
// (second-order differences a thousandth of the neighbouring interval long; a corner keeps both
// sides). With a tolerance: an interval that one Hermite segment cannot play within it (with the
// curve's tangents, or slerp's) gets keys at its middle, halving down to kMinRefineSeconds (or
// float32 times); then from each kept key the farthest key that one segment reaches within it
// (doubling, then halving the reach; every kept segment is checked). Where no segment is within,
// the report's error says by how much. First and last keys are always kept. Cost: O(points ×
// log(points a segment)) Hermite evaluations, and curve evaluations where gaps are halved.
HermiteFit fitHermite(CurveSampler& curve, const KeySequence& keys, const CheckPoints& checks, const HermiteFitOptions& options);

}  // namespace rotkey
