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

}  // namespace rotkey
