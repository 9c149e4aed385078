#include "stride/hzd/friction_compensation.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace stride::hzd {

FrictionCompensation::FrictionCompensation(std::vector<DriveFriction> drives,
                                           const FrictionCompensationParams& p)
    : drives_(std::move(drives)),
      params_(p),
      tau_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(drives_.size()))) {}

const Eigen::VectorXd& FrictionCompensation::step(const Input& in) {
    const auto n = static_cast<Eigen::Index>(drives_.size());
    if (in.qd->size() != n || in.qdd->size() != n)
        throw std::invalid_argument("FrictionCompensation: qd/qdd size differs from the drives");
    tau_.setZero(n);
    if (!params_.enabled) return tau_;
    for (Eigen::Index j = 0; j < n; ++j) {
        const DriveFriction& f = drives_[static_cast<std::size_t>(j)];
        const double w = (*in.qd)[j];
        const double w_dir = w + (*in.qdd)[j] * params_.lookahead_s;
        // The servo model's friction magnitude at the measured rate (static at rest, Stribeck).
        tau_[j] = std::tanh(w_dir / params_.sign_rate_rad_s) * actuation::frictionMagnitude(f, w);
    }
    return tau_;
}

}  // namespace stride::hzd
