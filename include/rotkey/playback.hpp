// Playing a track: its value at any time, exactly as the track's interpolation defines it.
// For glTF-derived tracks this is glTF 2.0 Appendix C: STEP holds, LINEAR rotations slerp on
// the short path, CUBICSPLINE is Hermite on components with tangents scaled by the key
// interval (then normalised for rotations); before the first key and after the last the end
// value holds.
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "rotkey/bezier_segment.hpp"
#include "rotkey/interpolate.hpp"
#include "rotkey/track.hpp"

namespace rotkey {

// Where a time falls: segment index k (t_k <= t < t_{k+1}) and u in [0, 1) within it; times
// outside the key range clamp to the first or last key (u = 0).
struct SegmentPosition {
  size_t segment;
  double u;
};
SegmentPosition locate(const std::vector<double>& times, double t);
// The same, starting the search at *hint (the segment of the previous call) and updating it:
// sampling in time order then costs O(1) per sample instead of a binary search.
SegmentPosition locate(const std::vector<double>& times, double t, size_t* hint);

class RotationCurve;

// A curve's one-sided derivatives at a key, in R⁴ per second: from the left (in) and from the
// right (out); zero before the first key and after the last, where the curve holds.
struct KeyDerivatives {
  Quat in, out;
};

// What sampling a curve remembers from one sample to the next (ozz-animation's
// SamplingJob::Context): the segment of the last sample, the Bézier controls of the last keys
// and the turn bounds of the segments ahead. With it, samples in time order cost O(1) each
// instead of a binary search, and a Bézier key's controls are computed once, not at every
// sample. A fresh cursor is always right, only slower; one cursor serves one thread.
class CurveCursor {
 private:
  friend class RotationCurve;
  struct CachedControls {
    size_t key = static_cast<size_t>(-1);
    KeyControls controls;
  };
  size_t segment_ = 0;  // of the last sample
  size_t located_ = 0;  // of the last locate()
  std::array<CachedControls, 8> bezier_controls_;  // key k in slot k % 8
  // The Bézier segments last sampled, segment k in slot k % 2: an interval's check points
  // take several points of each segment, and its ends alternate between two.
  struct CachedSegment {
    size_t segment = static_cast<size_t>(-1);
    BezierSegment curve;
  };
  std::array<CachedSegment, 2> bezier_segments_;
  // bezierTurnBoundsFromKeys of the segment last asked for that had none and a few after it,
  // from segment bezier_bounds_begin_ on: resampling at the keys asks for few, or none.
  std::vector<double> bezier_turn_bounds_;
  size_t bezier_bounds_begin_ = 0;
  WideSegmentCursor wide_;  // narrowSegmentsTurnLess's, in the curve's wide segments
  size_t euler_keys_[3] = {0, 0, 0};  // kEulerCurves: each angle's key of the last sample
};

// A rotation track prepared for sampling: sign-continuous keys and spline controls are built
// once, and never change; threads may share a curve, each sampling it with its own cursor
// (CurveSampler). The track must outlive the curve.
class RotationCurve {
 public:
  explicit RotationCurve(const Track& track);
  // The track's keys played with another interpolation (what resample --method means).
  RotationCurve(const Track& track, Interpolation interpolation);
  // The same with the track's rotations handed over as `keys` (made sign-continuous in place).
  RotationCurve(const Track& track, Interpolation interpolation, std::vector<Quat> keys);
  // The same with keys a reader made sign-continuous already (ContinuousSigns), and `signs`
  // the report of that; not for kCubicSpline, which plays its keys as given.
  RotationCurve(const Track& track, Interpolation interpolation, std::vector<Quat> keys, SignReport signs);
  // A curve keeps a reference to its track: a temporary would leave it dangling.
  explicit RotationCurve(Track&&) = delete;
  RotationCurve(Track&&, Interpolation) = delete;
  Interpolation interpolation() const { return interpolation_; }
  // The curve at time t (clamped to the keys' range).
  Quat at(double t, CurveCursor& cursor) const;
  // The same with a fresh cursor: a binary search, for a few samples.
  Quat at(double t) const {
    CurveCursor fresh;
    return at(t, fresh);
  }
  // The curve at u in [0, 1) of segment `segment` (from key segment to key segment + 1).
  Quat atSegment(size_t segment, double u, CurveCursor& cursor) const {
    // At a key, inline: grids often fall on keys. Readers normalise every key but CUBICSPLINE
    // values, which Hermite uses as stored.
    if ((u == 0.0 || segment + 1 >= keys_.size()) && interpolation_ != Interpolation::kCubicSpline) return keys_[segment];
    return insideSegment(segment, u, cursor);
  }
  const Track& track() const { return track_; }
  // The keys as played: sign-continuous, except for CUBICSPLINE (components as stored).
  const std::vector<Quat>& keys() const { return keys_; }
  // An upper bound of the angle the curve turns within segment k (from key k to key k+1), or
  // +inf where none is known cheaply (squad). A Bézier segment turns no more than its control
  // polygon (each de Casteljau step shortens it, by the triangle inequality on the sphere).
  double segmentTurnBound(size_t k, CurveCursor& cursor) const {
    // Inline for Bézier curves whose keys bound the segment, as good as all of them: resampling
    // asks once or twice a sample.
    const size_t i = k - cursor.bezier_bounds_begin_;  // past the end when k is before it
    if (i < cursor.bezier_turn_bounds_.size() && cursor.bezier_turn_bounds_[i] < std::numeric_limits<double>::infinity()) {
      return cursor.bezier_turn_bounds_[i];
    }
    return generalTurnBound(k, cursor);
  }
  // Whether segments [first, end) turn less than `angle` in all, known from the keys' widths
  // (SignReport's wide segments) without bounding each one: an nlerp segment of narrow keys
  // turns less than 10°, and a Bézier one less than kNarrowBezierSegmentBound where its
  // neighbours are narrow too and its interval is at most twice theirs. False when that does
  // not show it (segmentTurnBound may), and for other curves.
  bool narrowSegmentsTurnLess(size_t first, size_t end, double angle, CurveCursor& cursor) const;
  // The derivatives of the curve at key k, for the sign of keys()[k], into *out, where they have
  // a closed form: slerp (the arcs' velocities) and Bézier (three times the velocity along the
  // first leg of the segment after the key and the last leg of the one before, as de
  // Casteljau's ends are). False for other curves.
  bool derivativesAtKey(size_t k, CurveCursor& cursor, KeyDerivatives* out) const;
  // locate(track().times, t), quick when t moves forward from one call to the next.
  SegmentPosition locate(double t, CurveCursor& cursor) const { return rotkey::locate(track_.times, t, &cursor.located_); }
  // How many keys had to be negated to make signs continuous.
  int signFlips() const { return signs_.negated; }
  // The keys' dot products as given (signReport).
  const SignReport& signReport() const { return signs_; }

 private:
  // The Bézier controls of key k, computed when a segment first needs them and kept in the
  // cursor for the last few keys asked for (sampling moves forward): a curve sampled at its own
  // keys, or whose turn its keys bound, needs none, and no array of them is ever held.
  const KeyControls& bezierControlsOf(size_t k, CurveCursor& cursor) const;
  // Bézier segment k (from key k to key k + 1), set up when first sampled.
  const BezierSegment& bezierSegmentOf(size_t k, CurveCursor& cursor) const;
  double generalTurnBound(size_t k, CurveCursor& cursor) const;  // segmentTurnBound where it is not inline
  Quat insideSegment(size_t k, double u, CurveCursor& cursor) const;  // atSegment where it is not inline

  const Track& track_;
  Interpolation interpolation_;
  std::vector<Quat> keys_;            // sign-continuous
  std::vector<Quat> squad_controls_;  // s_i
  SignReport signs_;
};

// A curve with a cursor of its own: what one thread samples a curve through, in time order.
class CurveSampler {
 public:
  explicit CurveSampler(const RotationCurve& curve) : curve_(curve) {}
  Quat at(double t) { return curve_.at(t, cursor_); }
  Quat atSegment(size_t segment, double u) { return curve_.atSegment(segment, u, cursor_); }
  double segmentTurnBound(size_t k) { return curve_.segmentTurnBound(k, cursor_); }
  bool derivativesAtKey(size_t k, KeyDerivatives* out) { return curve_.derivativesAtKey(k, cursor_, out); }
  bool narrowSegmentsTurnLess(size_t first, size_t end, double angle) { return curve_.narrowSegmentsTurnLess(first, end, angle, cursor_); }
  SegmentPosition locate(double t) { return curve_.locate(t, cursor_); }
  const RotationCurve& curve() const { return curve_; }
  Interpolation interpolation() const { return curve_.interpolation(); }
  const Track& track() const { return curve_.track(); }
  const std::vector<Quat>& keys() const { return curve_.keys(); }
  const SignReport& signReport() const { return curve_.signReport(); }

 private:
  const RotationCurve& curve_;
  CurveCursor cursor_;
};

// The value of a translation, scale or weights track at t, track.width numbers.
void sampleValues(const Track& track, double t, double* out);

}  // namespace rotkey
