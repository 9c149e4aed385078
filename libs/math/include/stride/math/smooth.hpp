// Scalar shaping functions of the fused-angle gait: hard/soft coercion and sharp/smooth deadband.
// fused-angle paper §V (eq. 10, eq. 11, Fig. 3). All are pure functions of their arguments.
#pragma once

#include <cmath>

namespace stride::math {

/// Hard saturation of x to [lo, hi] (the paper's coerce(x, m, M)). Requires lo <= hi.
inline double coerce(double x, double lo, double hi) {
    return x < lo ? lo : (x > hi ? hi : x);
}

/// Sign with sgn(0) = 0.
inline double sgn(double x) {
    return static_cast<double>((x > 0.0) - (x < 0.0));
}

/// Sharp deadband of radius r >= 0: 0 inside [-r, r], x - r sgn(x) outside (continuous, not C1).
inline double sharpDeadband(double x, double r) {
    if (r <= 0.0) return x;
    return std::fabs(x) <= r ? 0.0 : x - r * sgn(x);
}

/// Smooth deadband of radius r >= 0, eq. (11): x^2/(4r) sgn(x) for |x| < 2r, x - r sgn(x) outside.
/// Both pieces meet with value r and slope 1 at |x| = 2r, so the function is C1; r <= 0 gives the
/// identity.
inline double smoothDeadband(double x, double r) {
    if (r <= 0.0) return x;
    const double ax = std::fabs(x);
    if (ax < 2.0 * r) return sgn(x) * ax * ax / (4.0 * r);
    return x - r * sgn(x);
}

/// Soft coercion (smooth saturation) of x to the open interval (lo, hi) with buffer b, eq. (10):
/// identity on [lo + b, hi - b], exponential approach to the limit inside the buffer. Value and
/// slope are continuous at the buffer edges (C1). The buffer is clamped to (0, (hi - lo)/2]; b <= 0
/// (or hi <= lo) degrades to hard coercion.
inline double coerceSoft(double x, double lo, double hi, double b) {
    if (hi <= lo) return 0.5 * (lo + hi);
    const double half = 0.5 * (hi - lo);
    if (b > half) b = half;
    if (b <= 0.0) return coerce(x, lo, hi);
    if (x > hi - b) return hi - b * std::exp(-(x - (hi - b)) / b);
    if (x < lo + b) return lo + b * std::exp((x - (lo + b)) / b);
    return x;
}

/// Slope-limited step: moves `current` toward `target` by at most max_up_per_s * dt upwards and
/// max_down_per_s * dt downwards (both >= 0). Used for command slope limiting.
inline double slopeLimit(double current, double target, double max_up_per_s, double max_down_per_s,
                         double dt) {
    return current + coerce(target - current, -max_down_per_s * dt, max_up_per_s * dt);
}

}  // namespace stride::math
