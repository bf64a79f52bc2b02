#include "rotkey/check_spacing.hpp"

#include <algorithm>
#include <cmath>

namespace rotkey {

CheckSpacing checkSpacing(double t0, const Quat& q0, const double* times, const Quat* values, const unsigned char* bends, size_t count,
                          double t1, const Quat& q1, double known_acceleration) {
  // Walk the points keeping the last two distinct ones: the velocity between them, and the
  // second difference once there are three with no bend at the middle one.
  double largest_difference = 0;
  double previous_time = t0;
  Quat previous = q0;
  bool have_velocity = false;
  Quat velocity;  // (c_k − c_{k−1}) / h, R⁴ per second
  double previous_h = 0;
  bool previous_bends = true;  // t0: no second difference around it
  double excess_without_acceleration = 0;  // max h²/8 · ω²
  double largest_h_squared = 0;
  // Points nearer than this to the last are left out: an evenly spaced point that falls on a
  // key to rounding would make a second difference of rounding errors over a nanosecond.
  const double nearest = 1e-6 * (t1 - t0);
  const auto visit = [&](double t, const Quat& given, bool bends_here) {
    const double h = t - previous_time;
    if (!(h > nearest)) {
      previous_bends = previous_bends || bends_here;
      return;
    }
    const Quat q = matchSign(previous, given);
    const Quat v = (q - previous) * (1 / h);
    const double speed_squared = quatDot(v, v);
    if (have_velocity && !previous_bends) {
      const Quat d = (v - velocity) * (2 / (h + previous_h));
      largest_difference = std::max(largest_difference, quatLength(d));
    }
    excess_without_acceleration = std::max(excess_without_acceleration, h * h / 8 * speed_squared);
    largest_h_squared = std::max(largest_h_squared, h * h);
    velocity = v;
    have_velocity = true;
    previous_h = h;
    previous_time = t;
    previous = q;
    previous_bends = bends_here;
  };
  for (size_t k = 0; k < count; ++k) visit(times[k], values[k], bends[k] != 0);
  visit(t1, q1, true);
  CheckSpacing out;
  out.acceleration = std::max(known_acceleration, kAccelerationFactor * largest_difference);
  // max_j h_j²/8 · (a + ω_j²) ≤ max h²/8 · a + max h_j²/8 · ω_j²: a bound, and within a factor
  // of two of the max itself.
  out.excess = largest_h_squared / 8 * out.acceleration + excess_without_acceleration;
  return out;
}

}  // namespace rotkey
