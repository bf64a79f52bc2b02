#include "rotkey/slerp_weight.hpp"

#include <cmath>

namespace rotkey {
namespace {

// 1 / (i(2i + 1)): the series' denominators, so that a term costs multiplications only.
constexpr int kMaxTerms = 40;  // the worst case, cos φ = 0.5 and u = 3, needs 28
struct Reciprocals {
  double value[kMaxTerms + 1];
  constexpr Reciprocals() : value() {
    for (int i = 1; i <= kMaxTerms; ++i) value[i] = 1.0 / (static_cast<double>(i) * (2 * i + 1));
  }
};
constexpr Reciprocals kReciprocals;

}  // namespace

SlerpWeights slerpWeights(double cos_angle, double u) {
  const double d = cos_angle - 1;
  const double v = 1 - u;
  const double u2 = u * u, v2 = v * v;
  double term_u = 1, sum_u = 1, term_v = 1, sum_v = 1;
  // Stop once both terms are below a tenth of the last place of a weight near 1: from there on
  // every term is smaller than the one before.
  for (int i = 1; i <= kMaxTerms && (std::fabs(term_u) > 1e-17 || std::fabs(term_v) > 1e-17); ++i) {
    const double step = kReciprocals.value[i] * d, square = static_cast<double>(i) * i;
    term_u *= (u2 - square) * step;
    term_v *= (v2 - square) * step;
    sum_u += term_u;
    sum_v += term_v;
  }
  return {v * sum_v, u * sum_u};
}

int SlerpWeightsAt::termsFor(double one_minus_cos) {
  const double ratio = 0.5 * one_minus_cos;  // the bound of each term over the one before
  double left_out = 2 * ratio;               // 2·ratio^(terms + 1) with terms = 0
  for (int terms = 1; terms <= kMaxTerms; ++terms) {
    left_out *= ratio;
    if (left_out <= 1e-17) return terms;
  }
  return kMaxTerms + 1;
}

SlerpWeightsAt::SlerpWeightsAt(double u, int terms) : u_(u), v_(1 - u), terms_(terms) {
  const double u2 = u * u, v2 = v_ * v_;
  double term_u = 1, term_v = 1;
  for (int i = 1; i <= terms; ++i) {
    const double square = static_cast<double>(i) * i;
    term_u *= (u2 - square) * kReciprocals.value[i];
    term_v *= (v2 - square) * kReciprocals.value[i];
    coefficient_u_[i - 1] = term_u;
    coefficient_v_[i - 1] = term_v;
  }
}

}  // namespace rotkey
