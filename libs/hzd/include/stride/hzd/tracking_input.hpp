// What the output controllers (swing ankle eq. 16/28, partial joints eq. 21/29) read: the state,
// the reference at the present θ (eq. 9) and the step-start modification.
#pragma once

#include <Eigen/Core>

#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/step_start_polynomial.hpp"

namespace stride::hzd {

struct TrackingInput {
    const Eigen::VectorXd* q = nullptr;
    const Eigen::VectorXd* qd = nullptr;
    const Eigen::VectorXd* h = nullptr;    ///< h^d(θ)
    const Eigen::VectorXd* dh = nullptr;   ///< ∂h^d/∂θ
    const Eigen::VectorXd* ddh = nullptr;  ///< ∂²h^d/∂θ²
    double theta = 0.0, theta_rate = 0.0;
    const StanceRoles* roles = nullptr;
    /// u_c or ξ_xyc (eq. 26–29) of this controller's outputs; null: no modification.
    const StepStartPolynomial* modification = nullptr;
};

}  // namespace stride::hzd
