#include "stride/hzd/step_start_state.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <stdexcept>

namespace stride::hzd {

StepStartState stepStartState(const model::RobotModel& model, const BipedRoles& roles,
                              const ReferenceGait& reference, const StepStartErrors& errors) {
    StepStartState out;
    out.stance = common::Side::kLeft;
    const StanceRoles& r = roles.roles(out.stance);
    TimeSample t0;
    reference.atPhase(0.0, t0);
    out.q = t0.q;
    out.qd = t0.qd;
    const Eigen::Isometry3d target = model.linkPose(out.q, r.swing_foot_link, r.stance_foot_link);
    out.q[r.q2] += errors.q2_rad;
    out.qd[r.q2] += errors.q2_rate_rad_s;
    // θ̇ = c_θ · q̇ (eq. 8) with c_θ = ±1 on the stance ankle pitch.
    out.qd[r.stance_ankle_pitch] += errors.theta_rate_rad_s / r.theta_coeff[r.stance_ankle_pitch];

    // The swing leg but its ankle yaw: chain positions 8..13 (q8..q13; q14 is the ankle yaw).
    std::array<int, 6> leg{};
    std::copy(r.chain.begin() + 7, r.chain.begin() + 13, leg.begin());
    Eigen::Matrix<double, 6, 1> e;
    for (int it = 0; it < 50; ++it) {
        const Eigen::Isometry3d now = model.linkPose(out.q, r.swing_foot_link, r.stance_foot_link);
        const Eigen::AngleAxisd rot(target.linear() * now.linear().transpose());
        e.head<3>() = target.translation() - now.translation();
        e.tail<3>() = rot.axis() * rot.angle();
        out.residual = std::max(e.head<3>().norm(), e.tail<3>().norm());
        if (out.residual < 1e-12) break;
        // Jacobian of the swing foot frame in the stance frame (point = the foot origin).
        const Eigen::MatrixXd J = model.frameJacobian(out.q, r.swing_foot_link, r.stance_foot_link);
        Eigen::Matrix<double, 6, 6> Js;
        for (int k = 0; k < 6; ++k) Js.col(k) = J.col(leg[static_cast<size_t>(k)]);
        const Eigen::Matrix<double, 6, 1> dq = Js.partialPivLu().solve(e);
        for (int k = 0; k < 6; ++k) out.q[leg[static_cast<size_t>(k)]] += dq[k];
    }
    if (!(out.residual < 1e-9))
        throw std::runtime_error("stepStartState: the swing leg re-solve did not converge");
    return out;
}

}  // namespace stride::hzd
