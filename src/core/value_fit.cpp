#include "rotkey/value_fit.hpp"

#include <algorithm>
#include <cassert>
#include <vector>

#include "rotkey/playback.hpp"
#include "rotkey/value_error.hpp"

namespace rotkey {
namespace {

// d/dt of intended at t from the left (`left`) or the right: the piece that side of t; zero
// outside the keys.
void derivative(const Track& intended, double t, bool left, double* out) {
  const int w = intended.width;
  std::fill(out, out + w, 0.0);
  const std::vector<double>& times = intended.times;
  if (times.size() < 2) return;
  // The piece [times[k], times[k + 1]] on that side of t.
  const auto after = left ? std::lower_bound(times.begin(), times.end(), t) : std::upper_bound(times.begin(), times.end(), t);
  if (after == times.begin() || after == times.end()) return;
  const size_t k = static_cast<size_t>(after - times.begin()) - 1;
  const double dt = times[k + 1] - times[k], u = (t - times[k]) / dt;
  const double* v = intended.values.data();
  for (int c = 0; c < w; ++c) {
    const double p0 = v[w * k + c], p1 = v[w * (k + 1) + c];
    if (intended.interpolation != Interpolation::kCubicSpline) {
      out[c] = (p1 - p0) / dt;
      continue;
    }
    // The derivative of glTF's Hermite (Appendix C) in t.
    const double m0 = intended.out_tangents[w * k + c], m1 = intended.in_tangents[w * (k + 1) + c];
    out[c] = ((6 * u * u - 6 * u) * (p0 - p1)) / dt + (3 * u * u - 4 * u + 1) * m0 + (3 * u * u - 2 * u) * m1;
  }
}

// intended from t0 through t1 as a track of its own: its keys inside, and its values (and
// tangents) at the two ends, which play the same pieces.
Track clipped(const Track& intended, double t0, double t1) {
  const int w = intended.width;
  const bool cubic = intended.interpolation == Interpolation::kCubicSpline;
  Track out = emptyLike(intended);
  out.interpolation = intended.interpolation;
  out.width = w;
  std::vector<double> value(static_cast<size_t>(w)), tangent(static_cast<size_t>(w));
  const auto add_end = [&](double t, bool is_start) {
    sampleValues(intended, t, value.data());
    out.times.push_back(t);
    out.values.insert(out.values.end(), value.begin(), value.end());
    if (!cubic) return;
    derivative(intended, t, !is_start, tangent.data());
    out.in_tangents.insert(out.in_tangents.end(), tangent.begin(), tangent.end());
    out.out_tangents.insert(out.out_tangents.end(), tangent.begin(), tangent.end());
  };
  add_end(t0, true);
  const auto first = std::upper_bound(intended.times.begin(), intended.times.end(), t0);
  const auto last = std::lower_bound(intended.times.begin(), intended.times.end(), t1);
  for (auto it = first; it < last; ++it) {
    const size_t k = static_cast<size_t>(it - intended.times.begin());
    out.times.push_back(*it);
    const auto from = static_cast<std::ptrdiff_t>(k * w), to = static_cast<std::ptrdiff_t>((k + 1) * w);
    out.values.insert(out.values.end(), intended.values.begin() + from, intended.values.begin() + to);
    if (cubic) {
      out.in_tangents.insert(out.in_tangents.end(), intended.in_tangents.begin() + from, intended.in_tangents.begin() + to);
      out.out_tangents.insert(out.out_tangents.end(), intended.out_tangents.begin() + from, intended.out_tangents.begin() + to);
    }
  }
  add_end(t1, false);
  return out;
}

double stored(double v, bool float32) { return float32 ? static_cast<double>(static_cast<float>(v)) : v; }

}  // namespace

void fitValueHermite(const Track& intended, double tolerance, bool float32, Track& keys) {
  assert(intended.interpolation != Interpolation::kStep);
  const int w = intended.width;
  const size_t n = keys.times.size();
  keys.interpolation = Interpolation::kCubicSpline;
  keys.in_tangents.assign(n * w, 0.0);
  keys.out_tangents.assign(n * w, 0.0);
  for (size_t k = 0; k < n; ++k) {
    if (k > 0) derivative(intended, keys.times[k], true, &keys.in_tangents[k * w]);
    if (k + 1 < n) derivative(intended, keys.times[k], false, &keys.out_tangents[k * w]);
  }
  if (n <= 2) return;
  // The segment from key i to key j as glTF plays it.
  const auto segment = [&](size_t i, size_t j) {
    Track s = emptyLike(keys);
    s.interpolation = Interpolation::kCubicSpline;
    s.width = w;
    s.times = {keys.times[i], keys.times[j]};
    for (const size_t k : {i, j}) {
      for (int c = 0; c < w; ++c) {
        s.values.push_back(stored(keys.values[k * w + c], float32));
        s.in_tangents.push_back(stored(keys.in_tangents[k * w + c], float32));
        s.out_tangents.push_back(stored(keys.out_tangents[k * w + c], float32));
      }
    }
    return s;
  };
  const auto within = [&](size_t i, size_t j) {
    return valueDistance(segment(i, j), clipped(intended, keys.times[i], keys.times[j])).max <= tolerance;
  };
  std::vector<size_t> kept{0};
  for (size_t at = 0; at + 1 < n;) {
    if (!within(at, at + 1)) {
      // The chord's slope at both ends plays the interval as LINEAR does.
      for (int c = 0; c < w; ++c) {
        const double slope = (keys.values[(at + 1) * w + c] - keys.values[at * w + c]) / (keys.times[at + 1] - keys.times[at]);
        keys.out_tangents[at * w + c] = keys.in_tangents[(at + 1) * w + c] = slope;
      }
      kept.push_back(++at);
      continue;
    }
    size_t good = at + 1, bad = n;
    for (size_t step = 2; good + 1 < n; step *= 2) {
      const size_t j = std::min(n - 1, at + step);
      if (!within(at, j)) {
        bad = j;
        break;
      }
      good = j;
    }
    while (bad - good > 1 && good + 1 < n) {
      const size_t j = good + (bad - good) / 2;
      (within(at, j) ? good : bad) = j;
    }
    kept.push_back(good);
    at = good;
  }
  Track out = emptyLike(keys);
  out.interpolation = Interpolation::kCubicSpline;
  out.width = w;
  for (const size_t k : kept) {
    out.times.push_back(keys.times[k]);
    const auto from = static_cast<std::ptrdiff_t>(k * w), to = static_cast<std::ptrdiff_t>((k + 1) * w);
    out.values.insert(out.values.end(), keys.values.begin() + from, keys.values.begin() + to);
    out.in_tangents.insert(out.in_tangents.end(), keys.in_tangents.begin() + from, keys.in_tangents.begin() + to);
    out.out_tangents.insert(out.out_tangents.end(), keys.out_tangents.begin() + from, keys.out_tangents.begin() + to);
  }
  keys = std::move(out);
}

}  // namespace rotkey
