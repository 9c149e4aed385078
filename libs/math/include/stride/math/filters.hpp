// Online filters of the fused-angle gait (fused-angle paper §V-A..C): mean filter, weighted line of
// best fit (WLBF) filter, exponentially weighted (EW) integrator, and a rate + rate-of-change
// limiter for commands. No allocation after construction; non-finite inputs are ignored so one bad
// sample never poisons the state.
#pragma once

#include <cstddef>
#include <vector>

namespace stride::math {

/// Number of samples covering `duration_s` at sample period `dt_s` (rounded, at least 1), so filter
/// lengths can be configured in seconds and stay right when the control rate changes.
/// Throws std::invalid_argument if dt_s <= 0 or duration_s < 0 or either is not finite.
std::size_t samplesForDuration(double duration_s, double dt_s);

/// Moving average over the last N samples (ring buffer). Before N samples have arrived, the mean of
/// the samples so far; 0 when empty.
class MeanFilter {
  public:
    /// capacity >= 1 (0 is treated as 1).
    explicit MeanFilter(std::size_t capacity = 1);

    /// Adds a sample (ignored if not finite) and returns the new mean.
    double add(double x);
    double mean() const { return count_ == 0 ? 0.0 : sum_ / static_cast<double>(count_); }
    std::size_t count() const { return count_; }
    std::size_t capacity() const { return buf_.size(); }
    bool full() const { return count_ == buf_.size(); }
    void reset();
    /// Changes the length; keeps the most recent min(count, capacity) samples.
    void resize(std::size_t capacity);

  private:
    std::vector<double> buf_;
    std::size_t head_ = 0;  // next write position
    std::size_t count_ = 0;
    std::size_t since_resum_ = 0;
    double sum_ = 0.0;
};

/// Weighted line of best fit filter (fused-angle paper §V-B): keeps the last N (t, x, w) samples
/// and fits x ≈ a + b (t - t_latest) by weighted linear least squares with the timestamps as the
/// independent variable. value() = a is the smoothed value at the latest time, slope() = b the
/// smoothed derivative. Time steps need not be constant; samples at (nearly) equal times are fine.
/// With one sample or all weight at one instant the slope is 0 and the value the weighted mean.
class WlbfFilter {
  public:
    struct Fit {
        double value = 0.0;  ///< fitted value at the latest sample time
        double slope = 0.0;  ///< fitted slope, units of x per second
        bool valid = false;  ///< false when no sample with positive weight is held
    };

    explicit WlbfFilter(std::size_t capacity = 2);

    /// Adds a sample. Negative weights are treated as 0; a sample with non-finite t, x or w is
    /// ignored (returns false).
    bool add(double t, double x, double w = 1.0);
    /// Fit over the held samples (computed on demand, O(N)).
    Fit fit() const;
    double value() const { return fit().value; }
    double slope() const { return fit().slope; }
    /// Fitted line evaluated at time t.
    double valueAt(double t) const;
    double latestTime() const { return latest_t_; }
    std::size_t count() const { return count_; }
    std::size_t capacity() const { return t_.size(); }
    void reset();
    void resize(std::size_t capacity);

  private:
    std::vector<double> t_, x_, w_;
    std::size_t head_ = 0;
    std::size_t count_ = 0;
    double latest_t_ = 0.0;
};

/// Exponentially weighted ("leaky") integrator, eq. (12)-(13) with the half-life of eq. (14):
///   I[n] = x[n] dt[n] + alpha[n] I[n-1],   alpha[n] = 0.5^(dt[n] / T_h).
/// Unlike upstream (whose dT was never set, so it summed per cycle), the sample is weighted by the
/// real time step, so I has units of x·s, a constant input x gives I -> x dt / (1 - alpha) ≈
/// x T_h / ln 2, and the state halves every T_h of zero input whatever the (jittering) rate.
/// half_life_s <= 0 gives alpha = 0 (I = x dt); +infinity gives a classical integrator.
class EwIntegrator {
  public:
    explicit EwIntegrator(double half_life_s = 5.0) : half_life_s_(half_life_s) {}

    /// Integrates x over dt (> 0; non-positive or non-finite dt, or non-finite x, leave the state
    /// unchanged) and returns the new value.
    double update(double x, double dt);
    /// Integrates zero input: the state decays by alpha(dt).
    double decay(double dt) { return update(0.0, dt); }
    double value() const { return value_; }
    void reset(double value = 0.0) { value_ = value; }
    double halfLife() const { return half_life_s_; }
    void setHalfLife(double half_life_s) { half_life_s_ = half_life_s; }
    /// alpha of eq. (14) for time step dt.
    double alpha(double dt) const;

  private:
    double half_life_s_;
    double value_ = 0.0;
};

/// Limits the rate of a signal (e.g. the gait command velocity) and the rate of change of that rate
/// (its "jerk"), braking in time so that a step in the target is reached without overshoot.
/// With max_rate_change_per_s2 >= 1e299 (the default) this is a plain slope limiter.
class RateLimiter {
  public:
    struct Params {
        double max_rate_per_s = 1.0;            ///< |dx/dt| limit, > 0
        double max_rate_change_per_s2 = 1e300;  ///< |d²x/dt²| limit, > 0 (>= 1e299: none)
        double decel_to_accel_ratio = 1.0;      ///< scales the rate limit when |x| shrinks
    };

    RateLimiter() = default;
    explicit RateLimiter(const Params& p, double initial = 0.0) : p_(p), x_(initial) {}

    /// Advances by dt toward target and returns the limited value.
    double update(double target, double dt);
    double value() const { return x_; }
    double rate() const { return v_; }
    void reset(double value = 0.0) {
        x_ = value;
        v_ = 0.0;
    }
    const Params& params() const { return p_; }

  private:
    Params p_;
    double x_ = 0.0;
    double v_ = 0.0;
};

}  // namespace stride::math
