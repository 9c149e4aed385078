#include "stride/hzd/computed_torque.hpp"

#include <cmath>

namespace stride::hzd {

ComputedTorqueController::ComputedTorqueController(const model::RobotModel& model,
                                                   const BipedRoles& roles,
                                                   const ReferenceGait& reference,
                                                   const ComputedTorqueParams& params)
    : model_(model), roles_(roles), ref_(reference), params_(params), qc_(model.numDofs()) {}

const ComputedTorqueController::Output& ComputedTorqueController::step(const Input& in) {
    const int n = model_.numDofs();
    out_.ok = false;
    out_.tau.setZero(n);
    out_.qdd.setZero(n);
    if (in.q.size() != n || in.qd.size() != n || !in.q.allFinite() || !in.qd.allFinite() ||
        !std::isfinite(in.time_in_step_s) || !in.gravity_m_s2.allFinite()) {
        return out_;
    }
    const StanceRoles& r = roles_.roles(in.stance);
    out_.theta = r.theta_coeff.dot(in.q);
    const double T = ref_.duration();
    ref_.atPhase(in.time_in_step_s / T, ts_);
    if (in.stance == common::Side::kRight) {
        const Eigen::MatrixXd& E = roles_.legExchange();
        ts_.q = E * ts_.q;
        ts_.qd = E * ts_.qd;
        ts_.qdd = E * ts_.qdd;
    }
    const bool new_step = in.step_started || !have_stance_ || in.stance != last_stance_;
    have_stance_ = true;
    last_stance_ = in.stance;
    if (new_step) {
        qc_.clear(n);
        // The same fourth-order join as eq. (26)–(27), in t: from the error at t_0 to zero (C²)
        // at T/2. (With "θ" = t the rate θ̇_i is 1.)
        if (params_.impact_modification_enabled) {
            qc_.reset(in.q - ts_.q, in.qd - ts_.qd, in.time_in_step_s, 1.0, 0.5 * T);
        }
    }
    Eigen::VectorXd c, c1, c2;
    qc_.evaluate(in.time_in_step_s, c, c1, c2);
    out_.q_desired = ts_.q + c;
    out_.qdd = ts_.qdd + c2 - params_.kd_1_s * (in.qd - ts_.qd - c1) -
               params_.kp_1_s2 * (in.q - out_.q_desired);  // eq. (38)
    model_.inverseDynamics(r.stance_foot_link, in.q, in.qd, out_.qdd, in.gravity_m_s2, out_.tau);
    out_.ok = out_.tau.allFinite();
    if (!out_.ok) out_.tau.setZero(n);
    return out_;
}

}  // namespace stride::hzd
