#include "rotkey/bezier_segment.hpp"

#include "rotkey/interpolate.hpp"
#include "rotkey/slerp_weight.hpp"

namespace rotkey {

BezierSegment::BezierSegment(const Quat& p0, const Quat& p1, const Quat& p2, const Quat& p3) : p_{p0, p1, p2, p3} {
  double widest = 0;  // the largest 1 − cos φ of the legs (NaN if any is)
  for (int j = 0; j < 3; ++j) {
    d_[j] = quatDot(p_[j], p_[j + 1]) - 1;
    if (!(-d_[j] <= widest)) widest = -d_[j];
  }
  // A leg past a quarter turn on the 4-sphere (d < −1) would have slerp take the other sign;
  // the fast path's range ends far before that. NaN fails the comparison.
  const int terms = SlerpWeightsAt::termsFor(widest);
  terms_ = widest >= 0 && terms <= SlerpWeightsAt::kMaxTerms ? terms : 0;
}

namespace {

// de Casteljau on p, each pair weighed by `weights` from its cos φ − 1.
template <typename Weights>
Quat deCasteljau(const Quat (&p)[4], const double (&d)[3], const Weights& weights) {
  const auto mix = [&weights](const Quat& a, const Quat& b, double cos_minus_one) {
    const SlerpWeights w = weights(cos_minus_one);
    return a * w.a + b * w.b;
  };
  const Quat q01 = mix(p[0], p[1], d[0]), q12 = mix(p[1], p[2], d[1]), q23 = mix(p[2], p[3], d[2]);
  const Quat q012 = mix(q01, q12, quatDot(q01, q12) - 1), q123 = mix(q12, q23, quatDot(q12, q23) - 1);
  return quatNormalize(mix(q012, q123, quatDot(q012, q123) - 1));
}

template <int kTerms>
Quat deCasteljauWith(const Quat (&p)[4], const double (&d)[3], double u) {
  const SlerpWeightsAt weights(u, kTerms);
  return deCasteljau(p, d, [&weights](double cos_minus_one) { return weights(cos_minus_one, kTerms); });
}

}  // namespace

Quat BezierSegment::at(double u) const {
  // Legs of real motion between keys are a few degrees: up to 7 terms (legs of 14°), unrolled.
  switch (terms_) {
    case 0: return bezierPoint(p_[0], p_[1], p_[2], p_[3], u);
    case 1: return deCasteljauWith<1>(p_, d_, u);
    case 2: return deCasteljauWith<2>(p_, d_, u);
    case 3: return deCasteljauWith<3>(p_, d_, u);
    case 4: return deCasteljauWith<4>(p_, d_, u);
    case 5: return deCasteljauWith<5>(p_, d_, u);
    case 6: return deCasteljauWith<6>(p_, d_, u);
    case 7: return deCasteljauWith<7>(p_, d_, u);
    default: {
      const SlerpWeightsAt weights(u, terms_);
      return deCasteljau(p_, d_, weights);
    }
  }
}

}  // namespace rotkey
