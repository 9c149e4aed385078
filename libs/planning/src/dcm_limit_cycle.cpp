#include "stride/planning/dcm_limit_cycle.hpp"

#include <algorithm>
#include <cmath>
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

Eigen::Vector2d nominalDcm(const NominalStep& nominal, double omega0_rad_s, double time_in_step_s) {
    const Eigen::Vector2d xi_T = nominal.landing_m + nominal.dcm_offset_m;
    return xi_T * std::exp(omega0_rad_s * (time_in_step_s - nominal.duration_s));
}

}  // namespace stride::planning
