#include "resample_values.hpp"

#include <algorithm>
#include <cmath>

#include "rotkey/key_snap.hpp"
#include "rotkey/snorm16.hpp"
#include "rotkey/value_error.hpp"
#include "rotkey/value_fit.hpp"
#include "rotkey/value_reduce.hpp"

namespace rotkey {
namespace {

// Whether every key of `t` has the same values (as float32, with `float32`: as glTF stores them).
bool holdsStill(const Track& t, bool float32) {
  const auto stored = [float32](double v) { return float32 ? static_cast<double>(static_cast<float>(v)) : v; };
  for (size_t i = t.width; i < t.values.size(); ++i) {
    if (stored(t.values[i]) != stored(t.values[i % t.width])) return false;
  }
  return true;
}

// What a player shows of `t`'s values: glTF stores them as float32, compact storage keeps
// weights in [-1, 1] as normalised SHORT, and translations and scales at `bits` of
// VectorStorage where that is given.
Track played(const Track& t, const ResampleOptions& options, int bits) {
  Track out = t;
  if (!options.float32_times) return out;
  if (bits > 0) {
    options.vector_storage->decoded(t.values, bits, out.values);
    return out;
  }
  const bool shorts = options.storage && weightsFitSnorm16(t);
  for (double& v : out.values) v = shorts ? fromSnorm16(snorm16(v)) : static_cast<double>(static_cast<float>(v));
  for (std::vector<double>* tangents : {&out.in_tangents, &out.out_tangents}) {
    for (double& v : *tangents) v = static_cast<double>(static_cast<float>(v));
  }
  return out;
}

// t's keys at `times`, sampled from the intended curve.
void sampleAt(const Track& intended, std::vector<double> times, Track& t) {
  t.times = std::move(times);
  t.values.assign(t.times.size() * static_cast<size_t>(intended.width), 0.0);
  for (size_t k = 0; k < t.times.size(); ++k) sampleValues(intended, snapToKey(intended.times, t.times[k]), &t.values[k * intended.width]);
}

// The grid with more times where it alone strays more than `allowed` from the intended curve:
// a linear or step curve's keys inside it (then it plays the curve exactly, up to the storage),
// a cubic's keys and then the midpoints of every interval, while the keys stay within 16 times
// the grid's and the input's. Times rounded as stored.
void densify(const Track& intended, double allowed, const ResampleOptions& options, int bits, Track& t) {
  const auto finish = [&](std::vector<double> times) {
    if (options.float32_times) roundToFloat32(times);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    sampleAt(intended, std::move(times), t);
  };
  const size_t most = 16 * (t.times.size() + intended.times.size());
  for (int round = 0; valueDistance(played(t, options, bits), intended).max > allowed; ++round) {
    std::vector<double> times = t.times;
    if (round == 0) {
      for (const double k : intended.times) {
        if (k > t.times.front() && k < t.times.back()) times.push_back(k);
      }
    } else {
      if (intended.interpolation != Interpolation::kCubicSpline || 2 * times.size() > most) return;
      for (size_t k = 0; k + 1 < t.times.size(); ++k) times.push_back(0.5 * (t.times[k] + t.times[k + 1]));
    }
    finish(std::move(times));
  }
}

// A grid time that snaps to a key is that key (snapToKey): the intended curve's key is
// measured there too, not a rounding step away.
void snapKeysToGrid(const std::vector<double>& grid, Track& intended) {
  for (size_t k = 0, g = 0; k < intended.times.size(); ++k) {
    while (g < grid.size() && grid[g] < intended.times[k] - keySnapSeconds(intended.times[k])) ++g;
    if (g == grid.size() || std::fabs(grid[g] - intended.times[k]) > keySnapSeconds(intended.times[k])) continue;
    const bool ordered = (k == 0 || intended.times[k - 1] < grid[g]) && (k + 1 == intended.times.size() || grid[g] < intended.times[k + 1]);
    if (ordered) intended.times[k] = grid[g];
  }
}

// Keys removed while the played output stays within `tolerance` of the intended curve: the
// kept segments within what the dense keys' own error leaves of it.
void reduceWithin(const Track& intended, double tolerance, const ResampleOptions& options, int bits, Track& t) {
  densify(intended, tolerance / 2, options, bits, t);
  const double dense_error = valueDistance(played(t, options, bits), intended).max;
  if (!(dense_error < tolerance) || t.times.size() <= 2) return;
  const Track stored = played(t, options, bits);
  const std::vector<size_t> kept = reduceValueKeys(stored.times, stored.values, t.width, tolerance - dense_error, t.interpolation == Interpolation::kStep);
  std::vector<double> times, values;
  for (const size_t k : kept) {
    times.push_back(t.times[k]);
    values.insert(values.end(), t.values.begin() + static_cast<std::ptrdiff_t>(k * t.width), t.values.begin() + static_cast<std::ptrdiff_t>((k + 1) * t.width));
  }
  t.times = std::move(times);
  t.values = std::move(values);
}

// The coarsest precision of VectorStorage whose keys (up to 256 of them, spread over the
// track) stay within a quarter of `tolerance` of their own; 0 (lossless) where none does.
int storageBits(const Track& t, double tolerance, const VectorStorage& storage) {
  const size_t keys = t.keyCount(), step = std::max<size_t>(1, keys / 256);
  std::vector<double> sample, decoded;
  for (size_t k = 0; k < keys; k += step) sample.insert(sample.end(), t.values.begin() + 3 * k, t.values.begin() + 3 * k + 3);
  for (const int bits : storage.precisions) {
    storage.decoded(sample, bits, decoded);
    double worst = 0;
    for (size_t k = 0; k < sample.size(); k += 3) {
      worst = std::max(worst, std::hypot(decoded[k] - sample[k], decoded[k + 1] - sample[k + 1], decoded[k + 2] - sample[k + 2]));
    }
    if (worst <= tolerance / 4) return bits;
  }
  return 0;
}

}  // namespace

ResampledTrack resampleValues(const Track& track, const std::vector<double>& grid, const ResampleOptions& options) {
  ResampledTrack out;
  Track intended = track;
  if (options.method == Interpolation::kStep) intended.interpolation = Interpolation::kStep;
  out.track = resampledTrackWithoutKeys(track, options);
  Track& t = out.track;
  const bool reducing = options.tolerance_distance && track.path != Path::kWeights;
  if (!reducing && options.method != Interpolation::kStep && grid == track.times) {
    // In place with no distance to reduce within: the input's own keys, tangents and
    // interpolation are the curve (LINEAR keys at a CUBICSPLINE input's times would not be).
    const Interpolation own = track.interpolation;
    t = track;
    t.interpolation = own == Interpolation::kCubicSpline || own == Interpolation::kStep ? own : Interpolation::kLinear;
    out.report.keys_in = out.report.keys_out = track.keyCount();
    if (options.measure) {  // what storage (weights as SHORT) costs
      const DistanceError error = valueDistance(played(t, options, 0), intended);
      out.report.max_distance = error.max;
      out.report.rms_distance = error.rms;
    }
    return out;
  }
  const bool cubic = t.interpolation == Interpolation::kCubicSpline;
  t.interpolation = cubic ? Interpolation::kLinear : t.interpolation;  // until the fit gives the keys tangents
  sampleAt(intended, grid, t);
  // Compact storage: a channel that holds still plays the same from its two ends, and its two
  // keys share the times of every other channel that does.
  if (options.storage && grid.size() > 2 && holdsStill(t, options.float32_times)) {
    t.times = {grid.front(), grid.back()};
    t.values.resize(2 * track.width);
  }
  if (options.measure || reducing) snapKeysToGrid(grid, intended);
  // Lossy storage only under a distance that bounds it, and not for tangents.
  const int bits = reducing && !cubic && options.vector_storage && options.float32_times && track.path != Path::kWeights
                       ? storageBits(t, *options.tolerance_distance, *options.vector_storage)
                       : 0;
  if (cubic) {
    // The candidates: the grid, with the input's corners (and more) where it alone strays.
    densify(intended, *options.tolerance_distance / 2, options, 0, t);
    fitValueHermite(intended, *options.tolerance_distance, options.float32_times, t);
  } else if (reducing) {
    reduceWithin(intended, *options.tolerance_distance, options, bits, t);
  }
  out.report.storage_precision = bits;
  out.report.keys_in = track.keyCount();
  out.report.keys_out = t.times.size();
  if (options.measure || reducing) {
    const DistanceError error = valueDistance(played(t, options, bits), intended);
    out.report.max_distance = error.max;
    out.report.rms_distance = error.rms;
    if (reducing && error.max > *options.tolerance_distance) out.report.unmet_distance = error.max;
  }
  return out;
}

}  // namespace rotkey
