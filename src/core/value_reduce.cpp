#include "rotkey/value_reduce.hpp"

#include <cmath>

namespace rotkey {
namespace {

// Whether the segment from key i to key j is within `tolerance` of every key between them.
bool segmentHolds(const std::vector<double>& times, const std::vector<double>& values, int width, double tolerance, size_t i, size_t j) {
  const double* a = &values[i * width];
  const double* b = &values[j * width];
  const double span = times[j] - times[i];
  const double limit = tolerance * tolerance;
  for (size_t k = i + 1; k < j; ++k) {
    const double s = (times[k] - times[i]) / span;
    const double* v = &values[k * width];
    double squared = 0;
    for (int c = 0; c < width; ++c) {
      const double d = a[c] + (b[c] - a[c]) * s - v[c];
      squared += d * d;
    }
    if (!(squared <= limit)) return false;
  }
  return true;
}

double distanceBetween(const std::vector<double>& values, int width, size_t i, size_t j) {
  double squared = 0;
  for (int c = 0; c < width; ++c) squared += std::pow(values[i * width + c] - values[j * width + c], 2);
  return std::sqrt(squared);
}

}  // namespace

std::vector<size_t> reduceValueKeys(const std::vector<double>& times, const std::vector<double>& values, int width, double tolerance, bool step) {
  const size_t n = times.size();
  std::vector<size_t> kept;
  if (n == 0) return kept;
  kept.push_back(0);
  if (step) {
    for (size_t k = 1; k + 1 < n; ++k) {
      if (!(distanceBetween(values, width, k, kept.back()) <= tolerance)) kept.push_back(k);
    }
  } else {
    for (size_t i = 0; i + 1 < n;) {
      // Doubling: the last step found to hold and the first that does not (or the end).
      size_t good = i + 1, bad = n;
      for (size_t stride = 2; i + stride < n; stride *= 2) {
        if (!segmentHolds(times, values, width, tolerance, i, i + stride)) {
          bad = i + stride;
          break;
        }
        good = i + stride;
      }
      if (bad == n && good != n - 1) (segmentHolds(times, values, width, tolerance, i, n - 1) ? good : bad) = n - 1;
      // Halving between them; a reach that holds is all that is needed, not the farthest.
      while (bad != n && bad - good > 1) {
        const size_t middle = good + (bad - good) / 2;
        (segmentHolds(times, values, width, tolerance, i, middle) ? good : bad) = middle;
      }
      if (good + 1 < n) kept.push_back(good);
      i = good;
    }
  }
  if (kept.back() != n - 1) kept.push_back(n - 1);
  return kept;
}

}  // namespace rotkey
