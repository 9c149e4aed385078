#include "stride/planning/dcm_limit_cycle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace stride::planning {

void validate(const DcmLimitCycleParams& p) {
    auto require = [](bool ok, const char* field, const char* what) {
        if (!ok)
            throw std::invalid_argument(std::string("DcmLimitCycleParams.") + field + ": " + what);
    };
    require(p.bins >= 1 && p.bins <= 1000, "bins", "must be in [1, 1000]");
    require(std::isfinite(p.learning_rate) && p.learning_rate > 0 && p.learning_rate <= 1,
            "learning_rate", "must be in (0, 1]");
    require(p.warmup_visits >= 0, "warmup_visits", "must be >= 0");
    require(std::isfinite(p.max_deviation_m) && p.max_deviation_m > 0, "max_deviation_m",
            "must be > 0");
}

DcmLimitCycle::DcmLimitCycle(const DcmLimitCycleParams& params) : params_(params) {
    validate(params_);
    reset();
}

void DcmLimitCycle::reset() {
    mean_.assign(2 * static_cast<std::size_t>(params_.bins), Eigen::Vector2d::Zero());
    visits_.assign(2 * static_cast<std::size_t>(params_.bins), 0);
}

std::size_t DcmLimitCycle::bin(common::Side stance, double phase_fraction) const {
    const double s = std::isfinite(phase_fraction) ? std::clamp(phase_fraction, 0.0, 1.0) : 0.0;
    const int k = std::min(params_.bins - 1, static_cast<int>(s * params_.bins));
    return static_cast<std::size_t>((stance == common::Side::kLeft ? 0 : params_.bins) + k);
}

Eigen::Vector2d DcmLimitCycle::expected(common::Side stance, double phase_fraction) const {
    if (!params_.enabled) return Eigen::Vector2d::Zero();
    const std::size_t i = bin(stance, phase_fraction);
    const double w = params_.warmup_visits > 0
                         ? std::min(1.0, static_cast<double>(visits_[i]) / params_.warmup_visits)
                         : 1.0;
    return w * mean_[i];
}

void DcmLimitCycle::learn(common::Side stance, double phase_fraction,
                          const Eigen::Vector2d& deviation_m) {
    if (!params_.enabled || !deviation_m.allFinite() ||
        deviation_m.cwiseAbs().maxCoeff() > params_.max_deviation_m)
        return;
    const std::size_t i = bin(stance, phase_fraction);
    // The first visits average plainly (1/n), then exponentially: no start-up bias towards zero.
    const double a = std::max(params_.learning_rate, 1.0 / (visits_[i] + 1));
    mean_[i] += a * (deviation_m - mean_[i]);
    ++visits_[i];
}

void validate(const DcmStepModelParams& p) {
    auto require = [](bool ok, const char* field, const char* what) {
        if (!ok)
            throw std::invalid_argument(std::string("DcmStepModelParams.") + field + ": " + what);
    };
    require(p.bins >= 1 && p.bins <= 1000, "bins", "must be in [1, 1000]");
    require(std::isfinite(p.forgetting) && p.forgetting > 0 && p.forgetting <= 1, "forgetting",
            "must be in (0, 1]");
    require(p.warmup_steps >= 0, "warmup_steps", "must be >= 0");
    require(std::isfinite(p.min_excitation_m) && p.min_excitation_m >= 0, "min_excitation_m",
            "must be >= 0");
    require(std::isfinite(p.min_gain_ratio) && std::isfinite(p.max_gain_ratio) &&
                p.min_gain_ratio >= 0 && p.max_gain_ratio >= p.min_gain_ratio,
            "min_gain_ratio", "needs 0 <= min_gain_ratio <= max_gain_ratio");
    require(std::isfinite(p.max_deviation_m) && p.max_deviation_m > 0, "max_deviation_m",
            "must be > 0");
    require(std::isfinite(p.max_absorbed_x_m) && p.max_absorbed_x_m >= 0, "max_absorbed_x_m",
            "must be >= 0");
    require(std::isfinite(p.max_absorbed_y_m) && p.max_absorbed_y_m >= 0, "max_absorbed_y_m",
            "must be >= 0");
}

DcmStepModel::DcmStepModel(const DcmStepModelParams& params) : params_(params) {
    validate(params_);
    reset();
}

void DcmStepModel::reset() {
    const auto n = static_cast<std::size_t>(params_.bins);
    sxy_.assign(n, Eigen::Vector2d::Zero());
    sxx_.assign(n, Eigen::Vector2d::Zero());
    w_.assign(n, 0.0);
    step_sum_.assign(n, Eigen::Vector2d::Zero());
    step_n_.assign(n, 0);
    step_valid_ = true;
    steps_ = 0;
}

std::size_t DcmStepModel::bin(double phase_fraction) const {
    const double s = std::isfinite(phase_fraction) ? std::clamp(phase_fraction, 0.0, 1.0) : 0.0;
    return static_cast<std::size_t>(std::min(params_.bins - 1, static_cast<int>(s * params_.bins)));
}

void DcmStepModel::record(double phase_fraction, const Eigen::Vector2d& deviation_m) {
    if (!params_.enabled) return;
    // A step with a fall-sized (or invalid) sample is left out of the fit as a whole.
    if (!deviation_m.allFinite() || deviation_m.cwiseAbs().maxCoeff() > params_.max_deviation_m) {
        step_valid_ = false;
        return;
    }
    const std::size_t i = bin(phase_fraction);
    step_sum_[i] += deviation_m;
    ++step_n_[i];
}

void DcmStepModel::endStep(const Eigen::Vector2d& touchdown_deviation_m) {
    if (!params_.enabled) return;
    const bool use = step_valid_ && touchdown_deviation_m.allFinite() &&
                     touchdown_deviation_m.cwiseAbs().maxCoeff() <= params_.max_deviation_m;
    const double a = params_.forgetting;
    for (std::size_t i = 0; i < step_n_.size(); ++i) {
        if (use && step_n_[i] > 0) {
            const Eigen::Vector2d x = step_sum_[i] / step_n_[i];
            // Plain averages for the first steps, then exponential forgetting (no start-up bias).
            const double k = std::max(a, 1.0 / (steps_ + 1));
            sxy_[i] = (1 - k) * sxy_[i] + k * x.cwiseProduct(touchdown_deviation_m);
            sxx_[i] = (1 - k) * sxx_[i] + k * x.cwiseProduct(x);
            w_[i] = (1 - k) * w_[i] + k;
        }
        step_sum_[i].setZero();
        step_n_[i] = 0;
    }
    if (use) ++steps_;
    step_valid_ = true;
}

Eigen::Vector2d DcmStepModel::gain(double phase_fraction) const {
    const std::size_t i = bin(phase_fraction);
    Eigen::Vector2d g = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    const double min_var = params_.min_excitation_m * params_.min_excitation_m;
    for (int k = 0; k < 2; ++k)
        if (w_[i] > 0 && sxx_[i][k] / w_[i] > min_var && sxx_[i][k] > 0)
            g[k] = sxy_[i][k] / sxx_[i][k];  // least squares: sum d(s) d(T) / sum d(s)^2
    return g;
}

Eigen::Vector2d DcmStepModel::ratio(double phase_fraction, double lipm_gain) const {
    Eigen::Vector2d r = Eigen::Vector2d::Ones();
    if (!params_.enabled || !(lipm_gain > 0) || !std::isfinite(lipm_gain)) return r;
    const double fade = params_.warmup_steps > 0
                            ? std::min(1.0, static_cast<double>(steps_) / params_.warmup_steps)
                            : 1.0;
    const Eigen::Vector2d g = gain(phase_fraction);
    for (int k = 0; k < 2; ++k)
        if (std::isfinite(g[k]))
            r[k] = 1.0 + fade * (std::clamp(g[k] / lipm_gain, params_.min_gain_ratio,
                                            params_.max_gain_ratio) -
                                 1.0);
    return r;
}

Eigen::Vector2d DcmStepModel::absorbed(const Eigen::Vector2d& residual_m,
                                       const Eigen::Vector2d& ratio) const {
    Eigen::Vector2d r = residual_m;
    if (params_.absorption_limit_enabled) {
        r.x() = std::clamp(r.x(), -params_.max_absorbed_x_m, params_.max_absorbed_x_m);
        r.y() = std::clamp(r.y(), -params_.max_absorbed_y_m, params_.max_absorbed_y_m);
    }
    return (Eigen::Vector2d::Ones() - ratio).cwiseProduct(r);
}

Eigen::Vector2d nominalDcm(const NominalStep& nominal, double omega0_rad_s, double time_in_step_s) {
    const Eigen::Vector2d xi_T = nominal.landing_m + nominal.dcm_offset_m;
    return xi_T * std::exp(omega0_rad_s * (time_in_step_s - nominal.duration_s));
}

}  // namespace stride::planning
