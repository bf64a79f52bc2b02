// The weights of slerp without trigonometry, for keys that are near each other: the common
// case of every resample (consecutive keys of real motion are a few degrees apart).
#pragma once

namespace rotkey {

// Slerp of unit quaternions a, b with a·b = cos φ is (sin((1−u)φ)·a + sin(uφ)·b) / sin φ.
// Its two weights, of a and of b, for cos φ in [kSlerpWeightMinCos, 1] and u in
// [kSlerpWeightMinU, kSlerpWeightMaxU], each from the hypergeometric series (it continues
// U_{n−1}(cos φ) = sin(nφ)/sin φ to any n = u)
//   sin(uφ)/sin φ = u · Σ_i c_i,  c_0 = 1,  c_i = c_{i−1} · (u² − i²)/(i(2i + 1)) · (cos φ − 1),
// whose terms shrink by a factor (1 − cos φ)/2 or less once i > |u|: keys 10° apart need 4
// terms, 120° apart 28. Both series run in one loop, so their chains of products overlap.
// Agrees with the trigonometric form to within 2e-15.
struct SlerpWeights {
  double a, b;
};
SlerpWeights slerpWeights(double cos_angle, double u);

// Where the series is used: up to 120° between the rotations (60° on the 4-sphere), and from
// interpolation out to the extrapolations of the spline constructions (Double is u = 2).
constexpr double kSlerpWeightMinCos = 0.5;
constexpr double kSlerpWeightMinU = -2;
constexpr double kSlerpWeightMaxU = 3;

// The same weights at one u in [0, 1] for many pairs, with a number of terms fixed up front:
// the series' coefficients c_i/(cos φ − 1)^i depend on u alone, so a chain of slerps at one u
// (de Casteljau's) computes them once and then pays a short polynomial in cos φ − 1 a pair.
// For u in [0, 1] every |u² − i²|/(i(2i + 1)) is below 1/2, so the terms left out after
// `terms` are below 2·(|cos φ − 1|/2)^(terms + 1) together: termsFor gives the count that keeps
// them below 1e-17 for all pairs with |cos φ − 1| up to its argument.
class SlerpWeightsAt {
 public:
  static constexpr int kMaxTerms = 28;  // enough for cos φ ≥ kSlerpWeightMinCos (120° of rotation)
  // The fewest terms for pairs with 0 ≤ 1 − cos φ ≤ one_minus_cos, or kMaxTerms + 1 if
  // kMaxTerms are not enough.
  static int termsFor(double one_minus_cos);
  // u in [0, 1]; terms in [1, kMaxTerms].
  SlerpWeightsAt(double u, int terms);
  // The weights of a pair with cos φ − 1 = d (d ≤ 0, within termsFor's range).
  SlerpWeights operator()(double d) const { return sum(d, terms_); }
  // The same with the first `terms` terms only (1 ≤ terms ≤ the constructor's), for a pair
  // whose termsFor asks no more: one table at a fixed u serves pairs of any width. A count known
  // at compile time unrolls, and the coefficients stay in registers across a chain of pairs.
  SlerpWeights operator()(double d, int terms) const { return sum(d, terms); }

 private:
  // Both series by Horner's rule in d (inline: a constant count unrolls).
  SlerpWeights sum(double d, int terms) const {
    double sum_u = coefficient_u_[terms - 1], sum_v = coefficient_v_[terms - 1];
    for (int i = terms - 2; i >= 0; --i) {
      sum_u = coefficient_u_[i] + d * sum_u;
      sum_v = coefficient_v_[i] + d * sum_v;
    }
    return {v_ * (1 + d * sum_v), u_ * (1 + d * sum_u)};
  }

  double u_, v_;
  int terms_;
  double coefficient_u_[kMaxTerms], coefficient_v_[kMaxTerms];  // c_{i+1}/(cos φ − 1)^(i+1)
};

}  // namespace rotkey
