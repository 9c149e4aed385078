#include "stride/hzd/torque_walker.hpp"

#include <utility>

namespace stride::hzd {

TorqueWalker::TorqueWalker(model::RobotModel model, ReferenceGait reference,
                           const SoleGeometry& sole, std::vector<DriveFriction> drives,
                           Eigen::VectorXd torque_limit_nm, TorqueLaw law,
                           const TorqueWalkerParams& params)
    : model_(std::move(model)),
      roles_(model_, LegNames::withPrefix("left_"), LegNames::withPrefix("right_")),
      ref_(std::move(reference)),
      law_(law),
      params_(params),
      torque_limit_(std::move(torque_limit_nm)),
      tracker_(model_, roles_, ref_, sole, params.stance),
      predictor_(model_, roles_, params.latency),
      friction_(std::move(drives), params.friction) {
    if (law_ == TorqueLaw::kZmp)
        zmp_ = std::make_unique<ZmpController>(model_, roles_, ref_, sole.height_m, params_.zmp);
    else
        classical_ =
            std::make_unique<ComputedTorqueController>(model_, roles_, ref_, params_.classical);
}

const TorqueWalker::Output& TorqueWalker::step(const Input& in) {
    track_in_.q = in.q;
    track_in_.t_s = in.t_s;
    track_in_.estimator_stance = in.estimator_stance;
    track_in_.contact_left = in.contact_left;
    track_in_.contact_right = in.contact_right;
    const auto& st = tracker_.step(track_in_);
    out_.stance = st;
    // The laws act on the state their torque will meet, latency_ticks after the sample.
    const auto& pred = predictor_.step({in.q, in.qd, st.stance, st.time_in_step_s});

    out_.status = TorqueWalkerStatus::kOk;
    const Eigen::VectorXd* tau = nullptr;
    const Eigen::VectorXd* qdd = nullptr;
    if (law_ == TorqueLaw::kZmp) {
        ZmpController::Input zin;
        zin.q = pred.q;
        zin.qd = pred.qd;
        zin.stance = st.stance;
        zin.step_started = st.step_started;
        const auto& z = zmp_->step(zin);
        if (z.status == ZmpControlStatus::kSingular) out_.status = TorqueWalkerStatus::kSingular;
        if (z.status == ZmpControlStatus::kInvalidInput)
            out_.status = TorqueWalkerStatus::kInvalidInput;
        out_.zmp_m = z.zmp;
        out_.zmp_desired_m = z.zmp_desired;
        out_.rcond = z.rcond;
        tau = &z.tau;
        qdd = &z.qdd;
    } else {
        ComputedTorqueController::Input cin;
        cin.q = pred.q;
        cin.qd = pred.qd;
        cin.stance = st.stance;
        cin.step_started = st.step_started;
        cin.time_in_step_s = st.time_in_step_s;
        const auto& c = classical_->step(cin);
        if (!c.ok) out_.status = TorqueWalkerStatus::kInvalidInput;
        out_.rcond = 0.0;
        tau = &c.tau;
        qdd = &c.qdd;
    }

    // The reference at the present θ: the errors the paper plots (Fig. 5, 9, 10).
    const StanceRoles& r = roles_.roles(st.stance);
    const double theta_rate = r.theta_coeff.dot(in.qd);
    ref_.atTheta(st.theta, st.stance, roles_.legExchange(), sample_);
    if (law_ == TorqueLaw::kClassical) out_.zmp_desired_m = sample_.zmp;
    out_.theta_rate_rad_s = theta_rate;
    out_.phase = sample_.s;
    out_.theta_rate_error_rad_s = theta_rate - sample_.theta_rate_nom;
    out_.q2_error_rad = in.q[r.q2] - sample_.h[r.q2];
    out_.q2_rate_error_rad_s = in.qd[r.q2] - sample_.dh[r.q2] * theta_rate;
    out_.tau = *tau;
    // The drives' friction in the commanded direction (a failed law may leave no q̈: none then).
    if (qdd->size() == in.qd.size() && out_.tau.size() == in.qd.size())
        out_.tau += friction_.step({&in.qd, qdd});
    out_.max_torque_ratio = (out_.tau.cwiseAbs().array() / torque_limit_.array()).maxCoeff();
    out_.qdd = *qdd;

    if (out_.status != TorqueWalkerStatus::kOk) {
        predictor_.reset();  // no torques sent: the history has a gap
        return out_;
    }
    // What acts on the robot: the law's Γ within the drives' limits (the friction term added
    // above cancels the drives' friction, which the predictor's model does not have).
    predictor_.sent(tau->cwiseMax(-torque_limit_).cwiseMin(torque_limit_));
    const double h = params_.prediction_s;
    out_.position_ref_rad = in.q + in.qd * h + 0.5 * h * h * *qdd;
    out_.velocity_ref_rad_s = in.qd + *qdd * h;
    return out_;
}

}  // namespace stride::hzd
