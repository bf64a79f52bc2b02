#include "rotkey/value_error.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rotkey {
namespace {

// Component c of the polynomial of `track`'s segment k at u in [0, 1] (u = 1 is its limit from
// inside: a step segment still holds key k). Before the first key and from the last on, the
// end value holds (k = keyCount() − 1).
double inSegment(const Track& track, size_t k, int c, double u) {
  const int w = track.width;
  const double* v = track.values.data();
  if (k + 1 >= track.keyCount() || track.interpolation == Interpolation::kStep) return v[w * k + c];
  const double p0 = v[w * k + c], p1 = v[w * (k + 1) + c];
  if (track.interpolation != Interpolation::kCubicSpline) return p0 + (p1 - p0) * u;
  const double dt = track.times[k + 1] - track.times[k];
  const double m0 = dt * track.out_tangents[w * k + c], m1 = dt * track.in_tangents[w * (k + 1) + c];
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
}

// Where time t of the piece (a, b) lies in `track`: the segment holding the piece, and u there.
struct PiecePlace {
  size_t segment;
  double u0, u1;  // of a and of b
};
PiecePlace placeOf(const Track& track, double a, double b) {
  const std::vector<double>& times = track.times;
  const double middle = 0.5 * (a + b);
  if (times.size() < 2 || middle <= times.front()) return {0, 0, 0};
  if (middle >= times.back()) return {times.size() - 1, 0, 0};
  const size_t k = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), middle) - times.begin()) - 1;
  const double span = times[k + 1] - times[k];
  return {k, (a - times[k]) / span, (b - times[k]) / span};
}

double difference(const Track& played, const PiecePlace& p, const Track& intended, const PiecePlace& i, int c, double s) {
  return inSegment(played, p.segment, c, p.u0 + (p.u1 - p.u0) * s) - inSegment(intended, i.segment, c, i.u0 + (i.u1 - i.u0) * s);
}

// The largest |D(s)| over s in [0, 1] of the cubic (or lower) D through D(0), D(1/3), D(2/3), D(1).
double cubicExtremum(const double (&d)[4]) {
  // Power basis from the four values (Lagrange on 0, 1/3, 2/3, 1).
  const double c0 = d[0];
  const double c1 = (-11 * d[0] + 18 * d[1] - 9 * d[2] + 2 * d[3]) / 2;
  const double c2 = (18 * d[0] - 45 * d[1] + 36 * d[2] - 9 * d[3]) / 2;
  const double c3 = (-9 * d[0] + 27 * d[1] - 27 * d[2] + 9 * d[3]) / 2;
  const auto at = [&](double s) { return ((c3 * s + c2) * s + c1) * s + c0; };
  double best = std::max(std::fabs(d[0]), std::fabs(d[3]));
  // D'(s) = 3c3 s² + 2c2 s + c1.
  const double a = 3 * c3, b = 2 * c2;
  std::vector<double> roots;
  if (std::fabs(a) < 1e-300) {
    if (b != 0) roots.push_back(-c1 / b);
  } else {
    const double disc = b * b - 4 * a * c1;
    if (disc >= 0) {
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      roots.push_back(q / a);
      if (q != 0) roots.push_back(c1 / q);
    }
  }
  for (const double s : roots) {
    if (s > 0 && s < 1) best = std::max(best, std::fabs(at(s)));
  }
  return best;
}

}  // namespace

DistanceError valueDistance(const Track& played, const Track& intended) {
  DistanceError error;
  if (played.keyCount() == 0 || intended.keyCount() == 0) return error;
  std::vector<double> times;
  times.reserve(played.keyCount() + intended.keyCount());
  std::merge(played.times.begin(), played.times.end(), intended.times.begin(), intended.times.end(), std::back_inserter(times));
  times.erase(std::unique(times.begin(), times.end()), times.end());
  const bool cubic = played.interpolation == Interpolation::kCubicSpline || intended.interpolation == Interpolation::kCubicSpline;
  const int w = played.width;
  double sum_squared = 0;
  size_t points = 0;
  const auto distance = [&](const PiecePlace& p, const PiecePlace& i, double s) {
    double squared = 0;
    for (int c = 0; c < w; ++c) squared += std::pow(difference(played, p, intended, i, c, s), 2);
    sum_squared += squared;
    ++points;
    return std::sqrt(squared);
  };
  for (size_t n = 0; n + 1 < times.size(); ++n) {
    const double a = times[n], b = times[n + 1];
    const PiecePlace p = placeOf(played, a, b), i = placeOf(intended, a, b);
    double piece = std::max({distance(p, i, 0), distance(p, i, 0.5), distance(p, i, 1)});
    if (cubic) {
      double squared = 0;
      for (int c = 0; c < w; ++c) {
        const double d[4] = {difference(played, p, intended, i, c, 0), difference(played, p, intended, i, c, 1.0 / 3),
                             difference(played, p, intended, i, c, 2.0 / 3), difference(played, p, intended, i, c, 1)};
        squared += std::pow(cubicExtremum(d), 2);
      }
      piece = std::max(piece, std::sqrt(squared));
    }
    error.max = std::max(error.max, piece);
  }
  if (times.size() == 1) error.max = distance(placeOf(played, times[0], times[0]), placeOf(intended, times[0], times[0]), 0);
  error.rms = points ? std::sqrt(sum_squared / points) : 0;
  return error;
}

}  // namespace rotkey
