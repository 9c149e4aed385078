#include "stride/math/filters.hpp"

#include "stride/math/smooth.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::math {

std::size_t samplesForDuration(double duration_s, double dt_s) {
    if (!std::isfinite(dt_s) || dt_s <= 0.0 || !std::isfinite(duration_s) || duration_s < 0.0) {
        throw std::invalid_argument("samplesForDuration: need duration_s >= 0 and dt_s > 0, got " +
                                    std::to_string(duration_s) + " s and " + std::to_string(dt_s) +
                                    " s; check the filter length and control period settings");
    }
    const double n = std::round(duration_s / dt_s);
    return n < 1.0 ? 1 : static_cast<std::size_t>(n);
}

// ---------------------------------------------------------------------------------------- Mean

MeanFilter::MeanFilter(std::size_t capacity) : buf_(std::max<std::size_t>(capacity, 1), 0.0) {}

double MeanFilter::add(double x) {
    if (!std::isfinite(x)) return mean();
    const std::size_t n = buf_.size();
    if (count_ == n)
        sum_ -= buf_[head_];
    else
        ++count_;
    buf_[head_] = x;
    sum_ += x;
    head_ = (head_ + 1) % n;
    // The running sum accumulates rounding error; recompute it once per buffer length.
    if (++since_resum_ >= n) {
        since_resum_ = 0;
        sum_ = 0.0;
        for (std::size_t i = 0; i < count_; ++i) sum_ += buf_[(head_ + n - 1 - i) % n];
    }
    return mean();
}

void MeanFilter::reset() {
    head_ = count_ = since_resum_ = 0;
    sum_ = 0.0;
}

void MeanFilter::resize(std::size_t capacity) {
    capacity = std::max<std::size_t>(capacity, 1);
    const std::size_t n = buf_.size();
    const std::size_t keep = std::min(count_, capacity);
    std::vector<double> nb(capacity, 0.0);
    // Oldest kept sample first.
    for (std::size_t i = 0; i < keep; ++i) nb[i] = buf_[(head_ + n - keep + i) % n];
    buf_ = std::move(nb);
    count_ = keep;
    head_ = keep % capacity;
    since_resum_ = 0;
    sum_ = 0.0;
    for (std::size_t i = 0; i < keep; ++i) sum_ += buf_[i];
}

// ---------------------------------------------------------------------------------------- WLBF

WlbfFilter::WlbfFilter(std::size_t capacity) {
    capacity = std::max<std::size_t>(capacity, 1);
    t_.assign(capacity, 0.0);
    x_.assign(capacity, 0.0);
    w_.assign(capacity, 0.0);
}

bool WlbfFilter::add(double t, double x, double w) {
    if (!std::isfinite(t) || !std::isfinite(x) || !std::isfinite(w)) return false;
    const std::size_t n = t_.size();
    t_[head_] = t;
    x_[head_] = x;
    w_[head_] = std::max(w, 0.0);
    head_ = (head_ + 1) % n;
    count_ = std::min(count_ + 1, n);
    latest_t_ = t;
    return true;
}

WlbfFilter::Fit WlbfFilter::fit() const {
    Fit f;
    const std::size_t n = t_.size();
    // Times relative to the latest sample keep the normal equations well conditioned for large
    // absolute timestamps; two passes (means, then centred moments) avoid cancellation.
    double sw = 0.0, st = 0.0, sx = 0.0;
    for (std::size_t i = 0; i < count_; ++i) {
        const std::size_t k = (head_ + n - 1 - i) % n;
        const double tr = t_[k] - latest_t_;
        sw += w_[k];
        st += w_[k] * tr;
        sx += w_[k] * x_[k];
    }
    if (!(sw > 0.0)) return f;
    const double tm = st / sw, xm = sx / sw;
    double stt = 0.0, stx = 0.0;
    for (std::size_t i = 0; i < count_; ++i) {
        const std::size_t k = (head_ + n - 1 - i) % n;
        const double dt = (t_[k] - latest_t_) - tm;
        stt += w_[k] * dt * dt;
        stx += w_[k] * dt * (x_[k] - xm);
    }
    f.valid = true;
    // Degenerate spread in time (e.g. a single sample): no slope information.
    f.slope = (stt > 1e-18 * sw) ? stx / stt : 0.0;
    f.value = xm + f.slope * (0.0 - tm);
    return f;
}

double WlbfFilter::valueAt(double t) const {
    const Fit f = fit();
    return f.value + f.slope * (t - latest_t_);
}

void WlbfFilter::reset() {
    head_ = count_ = 0;
    latest_t_ = 0.0;
}

void WlbfFilter::resize(std::size_t capacity) {
    capacity = std::max<std::size_t>(capacity, 1);
    const std::size_t n = t_.size();
    const std::size_t keep = std::min(count_, capacity);
    std::vector<double> nt(capacity, 0.0), nx(capacity, 0.0), nw(capacity, 0.0);
    for (std::size_t i = 0; i < keep; ++i) {
        const std::size_t k = (head_ + n - keep + i) % n;
        nt[i] = t_[k];
        nx[i] = x_[k];
        nw[i] = w_[k];
    }
    t_ = std::move(nt);
    x_ = std::move(nx);
    w_ = std::move(nw);
    count_ = keep;
    head_ = keep % capacity;
}

// ---------------------------------------------------------------------------------- EW integrator

double EwIntegrator::alpha(double dt) const {
    if (!(half_life_s_ > 0.0)) return 0.0;
    if (std::isinf(half_life_s_)) return 1.0;
    return std::pow(0.5, dt / half_life_s_);  // eq. (14) with the real time step
}

double EwIntegrator::update(double x, double dt) {
    if (!std::isfinite(x) || !std::isfinite(dt) || dt <= 0.0) return value_;
    value_ = x * dt + alpha(dt) * value_;  // eq. (13), sample weighted by its time step
    return value_;
}

// ---------------------------------------------------------------------------------- rate limiter

double RateLimiter::update(double target, double dt) {
    if (!std::isfinite(target) || !std::isfinite(dt) || dt <= 0.0) return x_;
    const double e = target - x_;
    // Shrinking |x| uses the deceleration limit.
    const bool towards_zero = (x_ > 0.0 && e < 0.0) || (x_ < 0.0 && e > 0.0);
    const double vmax =
        p_.max_rate_per_s * (towards_zero ? std::max(p_.decel_to_accel_ratio, 0.0) : 1.0);
    const double j = p_.max_rate_change_per_s2;
    const double ae = std::fabs(e);
    // Largest rate from which the remaining distance can still be braked to zero in whole steps of
    // rate change j dt: distance j dt² k(k+1)/2 for rate k j dt. Also never more than reaching the
    // target in this step.
    const bool jerk_limited = j > 0.0 && j < 1e299;
    double v_brake = ae / dt;
    if (jerk_limited) {
        const double jd = j * dt;
        v_brake = std::min(v_brake, jd * (std::sqrt(0.25 + 2.0 * ae / (jd * dt)) - 0.5));
    }
    const double v_des = (e >= 0.0 ? 1.0 : -1.0) * std::min(vmax, v_brake);
    const double dv_max = jerk_limited ? j * dt : 1e300;
    v_ += coerce(v_des - v_, -dv_max, dv_max);
    x_ += v_ * dt;
    // Land exactly on the target once the remaining step is within one rate increment.
    if (std::fabs(target - x_) <= 1e-12 * (1.0 + std::fabs(target)) && std::fabs(v_) <= dv_max) {
        x_ = target;
        v_ = 0.0;
    }
    return x_;
}

}  // namespace stride::math
