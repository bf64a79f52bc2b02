// Resampling a track onto a grid of times with a chosen interpolation between its keys, and
// making the result safe for glTF's LINEAR playback (sign-continuous, no segment of 180° or
// more), optionally reduced to fewer keys within a guaranteed error.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rotkey/playback.hpp"
#include "rotkey/status.hpp"

namespace rotkey {

// t_k = first + k / fps from the integer k, in double, through `last`, which is always the
// final time (a grid point closer than kGridMergeSeconds before it is replaced by it, so no two
// output times collapse into one float32). Preconditions: fps > 0, last >= first, and
// uniformGridSize(first, last, fps) <= kMaxGridTimes.
constexpr double kGridMergeSeconds = 1e-6;
std::vector<double> uniformGrid(double first, double last, double fps);

// How many times uniformGrid makes at most (as a double: a hostile clip of 10^300 seconds must
// not overflow it); callers refuse more than kMaxGridTimes, which is 1 GiB of float32 rotations.
constexpr double kMaxGridTimes = double(size_t(1) << 26);
double uniformGridSize(double first, double last, double fps);

// Where refinement stops halving an interval: a tolerance that needs keys closer than this
// is not met (ResampleReport::unmet_error_rad).
constexpr double kMinRefineSeconds = 1e-5;
// Measuring a curve that is not a chain of great-circle arcs without a tolerance, check points
// are placed close enough that the error between them can exceed theirs by at most this much,
// and the reported largest error includes it: a bound, at most this far above the truth.
constexpr double kMeasureSlackRad = 2e-5;

// Rotation keys stored in fewer bits than float32 (--quantize, --compress): what a player
// decodes of a unit key at each precision the storage offers, the coarsest first. Resampling
// takes the coarsest whose keys stay within a quarter of the tolerance (without one, the finest)
// and reports it (ResampleReport::storage_precision). `decoded` must be deterministic.
// With `stored_bytes` (what a track's keys take stored at a precision, with their times or with
// times shared), a tolerance may instead keep every dense key at a coarser precision, when that
// stores smaller than the reduced keys.
struct RotationStorage {
  std::vector<int> precisions;
  // What a player decodes of unit quaternions stored at a precision (not normalised), one for
  // each: decoded(units, precision, out).
  std::function<void(const std::vector<Quat>&, int, std::vector<Quat>&)> decoded;
  std::function<size_t(const Track& keys, int precision, bool with_times)> stored_bytes;
};

// Translations and scales stored through a lossy filter (--compress, meshopt's EXPONENTIAL):
// the precisions it offers, the coarsest first, and what a player decodes of vectors of three
// (three numbers each) at one. Under a distance tolerance, resampling takes the coarsest whose
// keys stay within a quarter of it and reports it (ResampleReport::storage_precision).
struct VectorStorage {
  std::vector<int> precisions;
  std::function<void(const std::vector<double>&, int, std::vector<double>&)> decoded;
};

struct ResampleOptions {
  // How to fill between the input keys (kLinear: in the track's own representation, per-angle
  // for Euler keys); none: what the track itself means, its own interpolation.
  std::optional<Interpolation> method;
  std::optional<double> tolerance_rad;  // reduce keys within this error (and refine to reach it)
  // Translation and scale: reduce keys while their playback stays within this distance (the
  // channel's units) of the intended curve; where the grid alone strays further than half of
  // it, the input's keys join the grid (or, for a cubic input, the grid's midpoints). Weights
  // are not reduced.
  std::optional<double> tolerance_distance;
  // Fill the report's errors (costs as much as the resampling). Without it they stay 0, and a
  // tolerance is still checked for its warning.
  bool measure = true;
  // Output times will be stored as float32 (glTF): keys added by splitting get float32 times,
  // so that each value is the curve's at the time a player will show it. The grid must come
  // rounded already (roundToFloat32). Translation, scale and weights are measured with their
  // values rounded to float32 too.
  bool float32_times = false;
  // How rotations will be stored (glTF output), when not as float32: the keys are chosen
  // within what the storage leaves of the tolerance, and the report measures what a player
  // shows of the stored keys. Translation, scale and weights channels whose values are all
  // equal then keep only their first and last keys.
  std::optional<RotationStorage> storage;
  // How translations and scales will be stored under tolerance_distance, when lossy.
  std::optional<VectorStorage> vector_storage;
  // Write glTF CUBICSPLINE instead of LINEAR (step stays step): rotations fitted by
  // hermite_fit.hpp, within tolerance_rad at every instant of the specification's playback;
  // translations and scales under tolerance_distance by value_fit.hpp (without it they stay
  // LINEAR as sampled: a Hermite through every key would only triple them; weights likewise, as
  // they are not reduced). Rotations then leave `storage` aside: they are stored as float32,
  // whose tangents, per second, no normalised integer holds.
  bool cubic_spline = false;
};

// Rounds times to the float32 values glTF will store. A curve turning fast samples visibly
// differently at k/60 s and at its float32 neighbour; a player sees only the latter.
void roundToFloat32(std::vector<double>& times);

// What happened to one track, in the terms of the --report JSON.
struct ResampleReport {
  size_t keys_in = 0;
  size_t keys_out = 0;
  // Rotations: glTF playback of the output against the intended curve, as an angle: the
  // largest never below the truth (at most kMeasureSlackRad above it measuring only, and with
  // a tolerance within it when met), the RMS over the check points.
  double max_error_rad = 0;
  double rms_error_rad = 0;
  // With ResampleOptions::storage: the precision taken for the track's rotations; with
  // vector_storage, for a translation's or scale's (0: stored losslessly); else 0.
  int storage_precision = 0;
  // Translation, scale, weights: the same as a distance in the channel's units (value_error.hpp).
  double max_distance = 0;
  double rms_distance = 0;
  // With a tolerance the refinement could not meet (keys closer than kMinRefineSeconds would
  // be needed): the error reached, measured whatever `measure` says; else 0.
  double unmet_error_rad = 0;
  // With tolerance_distance not met (a cubic input whose grid could not be made dense enough):
  // the distance reached; else 0.
  double unmet_distance = 0;
  // CUBICSPLINE rotations: the keys the fit chose from (the grid, with the keys LINEAR's
  // refinement inserted); else 0.
  size_t candidate_keys = 0;
  int sign_flips_fixed = 0;  // input keys whose sign disagreed with the previous key
  int segments_split = 0;    // grid segments split because the curve turned >= 179° in them
  Warnings warnings;  // what changes what the user gets
  Warnings notes;     // what does not (input Euler keys near gimbal lock, converted exactly)
};

struct ResampledTrack {
  Track track;  // quaternion keys with step or slerp interpolation; vectors step or linear
  ResampleReport report;
};

// Samples the track on `grid` (sorted, strictly increasing). Rotation output: the intended
// curve's values at the grid, sign-continuous, with midpoints inserted where the curve turns
// by kMaxSlerpSegmentRad or more between neighbours, then (with a tolerance) keys inserted
// until LINEAR playback is within it at every check point and reduced (reduce.hpp). The report
// measures the output against the intended curve at every dense key and check point: for a
// chain of arcs its keys and the middles of its arcs, for other curves seven or more
// evenly spaced points an interval and the input keys. Translation, scale and weights are
// sampled with their own interpolation and written linear (step stays step), reduced within
// tolerance_distance, and measured whenever it is given.
ResampledTrack resampleTrack(const Track& track, const std::vector<double>& grid, const ResampleOptions& options);
// The track resampleTrack makes of `track` with `options`, without keys: what a writer needs
// of it before the keys are made.
Track resampledTrackWithoutKeys(const Track& track, const ResampleOptions& options);
// The same for a track done with once resampled: its rotations become the curve's keys, made
// sign-continuous where they are instead of in a copy. `track` keeps its other members and
// loses its rotations. `continuous_signs`: given when a reader made the (LINEAR or STEP)
// rotations sign-continuous already, as ContinuousSigns reported it.
ResampledTrack resampleTrack(Track&& track, const std::vector<double>& grid, const ResampleOptions& options,
                             std::optional<SignReport> continuous_signs = std::nullopt);

}  // namespace rotkey
