#include "stride/estimation/gyro_bias_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::estimation {
namespace {

[[noreturn]] void fail(const char* field, double v, const char* what) {
    throw std::invalid_argument(std::string("GyroBiasAutoCalibrationParams.") + field + " = " +
                                std::to_string(v) + ": " + what);
}

bool positiveFinite(double v) {
    return std::isfinite(v) && v > 0.0;
}

}  // namespace

void validate(const GyroBiasAutoCalibrationParams& p) {
    if (!positiveFinite(p.nominal_rate_hz))
        fail("nominal_rate_hz", p.nominal_rate_hz, "must be > 0");
    if (!positiveFinite(p.window_s)) fail("window_s", p.window_s, "must be > 0");
    if (p.window_s * p.nominal_rate_hz < 4.0)
        fail("window_s", p.window_s, "must cover at least 4 samples at nominal_rate_hz");
    if (p.window_s * p.nominal_rate_hz > 1e6)
        fail("window_s", p.window_s, "must cover at most 1e6 samples at nominal_rate_hz");
    if (!(std::isfinite(p.min_rest_duration_s) && p.min_rest_duration_s >= 0.0))
        fail("min_rest_duration_s", p.min_rest_duration_s, "must be finite and >= 0");
    if (!positiveFinite(p.max_gyro_std_rad_s))
        fail("max_gyro_std_rad_s", p.max_gyro_std_rad_s, "must be > 0");
    if (!positiveFinite(p.max_acc_std_m_s2))
        fail("max_acc_std_m_s2", p.max_acc_std_m_s2, "must be > 0");
    if (!positiveFinite(p.max_gyro_mean_change_rad_s))
        fail("max_gyro_mean_change_rad_s", p.max_gyro_mean_change_rad_s, "must be > 0");
    if (!positiveFinite(p.max_bias_rad_s)) fail("max_bias_rad_s", p.max_bias_rad_s, "must be > 0");
    if (!positiveFinite(p.averaging_time_s))
        fail("averaging_time_s", p.averaging_time_s, "must be > 0");
    if (!(p.forget_time_s > 0.0))
        fail("forget_time_s", p.forget_time_s, "must be > 0 (inf: never)");
}

GyroBiasAutoCalibrator::GyroBiasAutoCalibrator(const GyroBiasAutoCalibrationParams& params,
                                               const Eigen::Vector3d& initial_bias_rad_s)
    : params_(params) {
    validate(params_);
    n_ = static_cast<std::size_t>(std::lround(params_.window_s * params_.nominal_rate_hz));
    half_ = n_ / 2;
    buf_.resize(n_);
    reset(initial_bias_rad_s);
}

void GyroBiasAutoCalibrator::reset(const Eigen::Vector3d& bias_rad_s) {
    const std::uint64_t rejected = state_.rejected_samples;
    state_ = GyroBiasAutoCalibrationState{};
    state_.rejected_samples = rejected;
    state_.bias_rad_s = bias_rad_s.allFinite() ? bias_rad_s : Eigen::Vector3d::Zero();
    head_ = count_ = pushes_since_recompute_ = 0;
    g_ref_.setZero();
    a_ref_.setZero();
    g_sum_.setZero();
    g_sq_.setZero();
    a_sum_.setZero();
    a_sq_.setZero();
    g_new_sum_.setZero();
    window_gyro_var_.setZero();
    quiet_count_ = 0;
    quiet_time_s_ = 0.0;
    candidate_sum_.setZero();
    candidate_w_ = 0.0;
    noise_var_.setZero();
    interval_sum_.setZero();
    interval_w_ = 0.0;
    prior_bias_ = state_.bias_rad_s;
    prior_w_ = 0.0;
}

void GyroBiasAutoCalibrator::forget() {
    state_.averaged_time_s = 0.0;
    prior_w_ = 0.0;
    state_.confidence = 0.0;
    state_.bias_std_rad_s.setConstant(std::numeric_limits<double>::infinity());
}

void GyroBiasAutoCalibrator::recomputeSums() {
    // Re-reference to the current window mean and re-sum: bounds the round-off drift of the
    // running sums and keeps E[x^2] - E[x]^2 free of cancellation.
    Eigen::Vector3d gm = Eigen::Vector3d::Zero(), am = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < count_; ++k) {
        const Sample& s = buf_[(head_ + n_ - 1 - k) % n_];
        gm += s.gyro;
        am += s.acc;
    }
    if (count_ > 0) {
        gm /= static_cast<double>(count_);
        am /= static_cast<double>(count_);
    }
    g_ref_ = gm;
    a_ref_ = am;
    g_sum_.setZero();
    g_sq_.setZero();
    a_sum_.setZero();
    a_sq_.setZero();
    g_new_sum_.setZero();
    for (std::size_t k = 0; k < count_; ++k) {  // k = age, 0 = newest
        const Sample& s = buf_[(head_ + n_ - 1 - k) % n_];
        const Eigen::Vector3d dg = s.gyro - g_ref_, da = s.acc - a_ref_;
        g_sum_ += dg;
        g_sq_ += dg.cwiseAbs2();
        a_sum_ += da;
        a_sq_ += da.cwiseAbs2();
        if (k < half_) g_new_sum_ += dg;
    }
    pushes_since_recompute_ = 0;
}

bool GyroBiasAutoCalibrator::windowQuiet() {
    if (count_ < n_) return false;
    const double n = static_cast<double>(n_);
    const Eigen::Vector3d g_mean_d = g_sum_ / n, a_mean_d = a_sum_ / n;
    window_gyro_var_ = (g_sq_ / n - g_mean_d.cwiseAbs2()).cwiseMax(0.0);
    const Eigen::Vector3d a_var = (a_sq_ / n - a_mean_d.cwiseAbs2()).cwiseMax(0.0);
    const Eigen::Vector3d new_mean = g_new_sum_ / static_cast<double>(half_);
    const Eigen::Vector3d old_mean = (g_sum_ - g_new_sum_) / static_cast<double>(n_ - half_);
    const GyroBiasAutoCalibrationParams& p = params_;
    return window_gyro_var_.maxCoeff() <= p.max_gyro_std_rad_s * p.max_gyro_std_rad_s &&
           a_var.maxCoeff() <= p.max_acc_std_m_s2 * p.max_acc_std_m_s2 &&
           (new_mean - old_mean).cwiseAbs().maxCoeff() <= p.max_gyro_mean_change_rad_s &&
           (g_ref_ + g_mean_d).norm() <= p.max_bias_rad_s;
}

void GyroBiasAutoCalibrator::commit(const Eigen::Vector3d& mean_gyro, double weight_s) {
    if (!(weight_s > 0.0)) return;
    // Running mean with weight dt, saturating into a low-pass of time constant averaging_time_s.
    const double w_total = state_.averaged_time_s + weight_s;
    state_.bias_rad_s += (weight_s / w_total) * (mean_gyro - state_.bias_rad_s);
    state_.averaged_time_s = std::min(w_total, params_.averaging_time_s);

    // Sudden change test of this rest interval against the estimate it started from.
    interval_sum_ += weight_s * mean_gyro;
    interval_w_ += weight_s;
    if (prior_w_ > 0.0 && interval_w_ >= params_.change_test_time_s) {
        const Eigen::Vector3d m = interval_sum_ / interval_w_;
        const double inv_n = (1.0 / interval_w_ + 1.0 / prior_w_) / params_.nominal_rate_hz;
        const Eigen::Vector3d sigma = (noise_var_ * inv_n).cwiseSqrt();
        const Eigen::Vector3d diff = (m - prior_bias_).cwiseAbs();
        if ((diff.array() > params_.change_threshold_sigma * sigma.array()).any()) {
            state_.bias_rad_s = m;
            state_.averaged_time_s = std::min(interval_w_, params_.averaging_time_s);
            ++state_.bias_changes;
            prior_w_ = 0.0;  // the interval is the estimate now: nothing left to test against
        }
    }
}

const GyroBiasAutoCalibrationState& GyroBiasAutoCalibrator::update(
    double dt_s, const Eigen::Vector3d& gyro_rad_s, const Eigen::Vector3d& acc_m_s2) {
    if (!std::isfinite(dt_s) || dt_s <= 0.0 || !gyro_rad_s.allFinite() || !acc_m_s2.allFinite()) {
        ++state_.rejected_samples;
        return state_;
    }

    // Push into the window; remember the sample that falls out.
    const bool was_full = count_ == n_;
    Sample evicted{};
    if (was_full) {
        evicted = buf_[head_];  // oldest sits at the write position of a full ring
        const Eigen::Vector3d dg = evicted.gyro - g_ref_, da = evicted.acc - a_ref_;
        g_sum_ -= dg;
        g_sq_ -= dg.cwiseAbs2();
        a_sum_ -= da;
        a_sq_ -= da.cwiseAbs2();
        --count_;
    }
    if (count_ >= half_ && half_ > 0) {
        // The sample of age half_ - 1 moves into the older half.
        g_new_sum_ -= buf_[(head_ + n_ - half_) % n_].gyro - g_ref_;
    }
    if (count_ == 0) {
        g_ref_ = gyro_rad_s;
        a_ref_ = acc_m_s2;
    }
    buf_[head_] = Sample{gyro_rad_s, acc_m_s2, dt_s};
    head_ = (head_ + 1) % n_;
    ++count_;
    {
        const Eigen::Vector3d dg = gyro_rad_s - g_ref_, da = acc_m_s2 - a_ref_;
        g_sum_ += dg;
        g_sq_ += dg.cwiseAbs2();
        a_sum_ += da;
        a_sq_ += da.cwiseAbs2();
        g_new_sum_ += dg;
    }
    if (++pushes_since_recompute_ >= n_) recomputeSums();

    const bool quiet = windowQuiet();
    if (quiet) {
        ++quiet_count_;
        quiet_time_s_ += dt_s;
    } else {
        quiet_count_ = 0;
        quiet_time_s_ = 0.0;
        candidate_sum_.setZero();
        candidate_w_ = 0.0;
    }

    const bool resting = quiet && quiet_time_s_ >= params_.min_rest_duration_s;
    if (resting) noise_var_ = window_gyro_var_;
    if (resting && !state_.resting) {
        ++state_.rest_intervals;
        prior_bias_ = state_.bias_rad_s;
        prior_w_ = state_.averaged_time_s;
        interval_sum_.setZero();
        interval_w_ = 0.0;
        if (candidate_w_ > 0.0) commit(candidate_sum_ / candidate_w_, candidate_w_);
        candidate_sum_.setZero();
        candidate_w_ = 0.0;
    }
    // The evicted sample counts only if every window that held it was quiet (this one and the
    // n_ before it).
    if (was_full && quiet && quiet_count_ >= n_ + 1) {
        if (resting) {
            commit(evicted.gyro, evicted.dt);
        } else {
            candidate_sum_ += evicted.gyro * evicted.dt;
            candidate_w_ += evicted.dt;
        }
    }
    if (!resting && std::isfinite(params_.forget_time_s)) {
        state_.averaged_time_s *= std::exp(-dt_s / params_.forget_time_s);
    }

    state_.resting = resting;
    state_.rest_duration_s = quiet ? quiet_time_s_ : 0.0;
    state_.confidence = state_.averaged_time_s / params_.averaging_time_s;
    if (state_.averaged_time_s > 0.0) {
        // Mean of (averaged_time * rate) samples of variance noise_var.
        state_.bias_std_rad_s =
            (noise_var_ / (state_.averaged_time_s * params_.nominal_rate_hz)).cwiseSqrt();
    } else {
        state_.bias_std_rad_s.setConstant(std::numeric_limits<double>::infinity());
    }
    return state_;
}

}  // namespace stride::estimation
