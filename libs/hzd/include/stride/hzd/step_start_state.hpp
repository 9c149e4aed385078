// The state a walk on the reference gait starts from (§6.2, S9): the reference's post-impact
// state at θ_i (s = 0, left stance: q^d(0), q̇^d(0) = E I(q⁻) q̇⁻ by the reference's periodicity,
// eq. 7), optionally with the S9 initial errors on the stance ankle roll q2, its rate and θ̇. With
// a q2 error the robot rolls about the stance ankle, so the swing leg's hip (yaw, roll, pitch),
// knee and ankle (pitch, roll) are re-solved (Newton on the leg kinematics) to keep the swing foot
// at its pose relative to the stance foot: both feet flat on the ground, a consistent
// double-support configuration.
#pragma once

#include <Eigen/Core>

#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/reference_gait.hpp"

namespace stride::hzd {

struct StepStartErrors {
    double q2_rad = 0.0;            ///< added to the stance ankle roll
    double q2_rate_rad_s = 0.0;     ///< added to its rate
    double theta_rate_rad_s = 0.0;  ///< added to θ̇ (through the stance ankle pitch rate)
};

struct StepStartState {
    Eigen::VectorXd q, qd;  ///< model order
    common::Side stance = common::Side::kLeft;
    /// |swing foot pose − nominal| after the re-solve (m, rad; the larger): ~0 when it converged.
    double residual = 0.0;
};

/// Throws std::runtime_error when the swing-leg re-solve does not converge.
StepStartState stepStartState(const model::RobotModel& model, const BipedRoles& roles,
                              const ReferenceGait& reference, const StepStartErrors& errors);

}  // namespace stride::hzd
