#include "rotkey/slerp_weight.hpp"

#include <cmath>

namespace rotkey {
namespace {

// 1 / (i(2i + 1)): the series' denominators, so that a term costs multiplications only.
constexpr int kMaxTerms = 40;  // the worst case, cos φ = 0.5, needs 27
struct Reciprocals {
  double value[kMaxTerms + 1];
  constexpr Reciprocals() : value() {
    for (int i = 1; i <= kMaxTerms; ++i) value[i] = 1.0 / (static_cast<double>(i) * (2 * i + 1));
  }
};
constexpr Reciprocals kReciprocals;

}  // namespace

double slerpWeight(double cos_angle, double u) {
  const double d = cos_angle - 1;
  const double u2 = u * u;
  double term = 1, sum = 1;
  // Stop once a term no longer changes the sum, which is sin(uφ)/(u·sin φ) >= 1 (sine is concave).
  for (int i = 1; i <= kMaxTerms && std::fabs(term) > 1e-17; ++i) {
    term *= (u2 - static_cast<double>(i) * i) * kReciprocals.value[i] * d;
    sum += term;
  }
  return u * sum;
}

}  // namespace rotkey
