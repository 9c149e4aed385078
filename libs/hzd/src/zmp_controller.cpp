#include "stride/hzd/zmp_controller.hpp"

namespace stride::hzd {

void eventSteeringTerm(const Eigen::VectorXd& beta, double theta_s, double theta_f, double theta,
                       Eigen::VectorXd& value, Eigen::VectorXd& d1, Eigen::VectorXd& d2) {
    const Eigen::Index n = beta.size();
    value.setZero(n);
    d1.setZero(n);
    d2.setZero(n);
    const double span = theta_f - theta_s;
    if (!(span > 0.0) || theta <= theta_s) return;  // eq. (45): u_s ≡ 0 for θ ≤ θ_s
    const double s = (theta - theta_s) / span;
    value = beta * (s * s * s);  // b0..b3 of eq. (44): the triple root at θ_s is the C² join
    d1 = beta * (3.0 * s * s / span);
    d2 = beta * (6.0 * s / (span * span));
}

ZmpController::ZmpController(const model::RobotModel& model, const BipedRoles& roles,
                             const ReferenceGait& reference, double sole_height_m,
                             const ZmpControllerParams& params)
    : model_(model),
      roles_(roles),
      ref_(reference),
      params_(params),
      zmp_model_(model, sole_height_m),
      ankle_(model, params.swing_ankle),
      joints_(params.partial_joint) {}

const ZmpController::Output& ZmpController::step(const Input& in) {
    const int n = model_.numDofs();
    out_.status = ZmpControlStatus::kInvalidInput;
    out_.tau.setZero(n);
    out_.qdd.setZero(n);
    if (in.q.size() != n || in.qd.size() != n || !in.q.allFinite() || !in.qd.allFinite() ||
        !in.gravity_m_s2.allFinite() ||
        (in.beta.size() != 0 && (in.beta.size() != 10 || !in.beta.allFinite()))) {
        return out_;
    }
    const StanceRoles& r = roles_.roles(in.stance);
    const double theta = r.theta_coeff.dot(in.q);  // eq. (8)
    const double theta_rate = r.theta_coeff.dot(in.qd);
    ref_.atTheta(theta, in.stance, roles_.legExchange(), sample_);
    out_.theta = theta;
    out_.theta_rate = theta_rate;
    out_.phase = sample_.s;
    out_.zmp_desired = sample_.zmp;

    TrackingInput ai;
    ai.q = &in.q;
    ai.qd = &in.qd;
    ai.h = &sample_.h;
    ai.dh = &sample_.dh;
    ai.ddh = &sample_.ddh;
    ai.theta = theta;
    ai.theta_rate = theta_rate;
    ai.roles = &r;
    TrackingInput ji = ai;  // same state and reference, its own modification below
    if (in.beta.size() == 10) {
        // Eq. (43): the joint rows' reference h_j = h + u_s on the Q joints (u^d + u_s = C_u h_j
        // since C_u picks Q, eq. 19), u_s from θ_s = θ* (the Poincaré section) to θ_f.
        hj_ = sample_.h;
        dhj_ = sample_.dh;
        ddhj_ = sample_.ddh;
        const double theta_s = ref_.thetaSection();
        eventSteeringTerm(in.beta, theta_s, ref_.thetaEnd(), theta, us_, us1_, us2_);
        for (int k = 0; k < 10; ++k) {
            const int j = r.Q[static_cast<size_t>(k)];
            hj_[j] += us_[k];
            dhj_[j] += us1_[k];
            ddhj_[j] += us2_[k];
        }
        ji.h = &hj_;
        ji.dh = &dhj_;
        ji.ddh = &ddhj_;
    }

    const bool new_step = in.step_started || !have_stance_ || in.stance != last_stance_;
    have_stance_ = true;
    last_stance_ = in.stance;
    if (new_step) {
        // Eq. (27): y_3i, ẏ_3i and the ξ_xy counterparts of the state just after the impact.
        uc_.clear(10);
        xic_.clear(2);
        if (params_.impact_modification_enabled) {
            Eigen::VectorXd y, yd;
            joints_.error(ji, y, yd);
            uc_.reset(y, yd, theta, theta_rate, ref_.thetaMid());
            ankle_.step(ai, ankle_out_);
            xic_.reset(ankle_out_.xi.head<2>(), ankle_out_.xi_rate.head<2>(), theta, theta_rate,
                       ref_.thetaMid());
        }
    }
    ai.modification = &xic_;
    ji.modification = &uc_;

    zmp_model_.affine(r.stance_foot_link, in.q, in.qd, in.gravity_m_s2, sample_.zmp,
                      zmp_affine_);  // eq. (11)
    ankle_.step(ai, ankle_out_);     // eq. (17) / (28)
    joints_.step(ji, joint_out_);    // eq. (22) / (29)
    out_.xi = ankle_out_.xi;
    out_.y3 = joint_out_.y;

    A_.resize(n, n);
    B_.resize(n);
    A_.topRows(2) = zmp_affine_.W;
    A_.middleRows(2, 2) = ankle_out_.Ws;
    A_.bottomRows(10) = joint_out_.Wj;
    B_.head(2) = zmp_affine_.H;
    B_.segment(2, 2) = ankle_out_.Hs;
    B_.tail(10) = joint_out_.Hj;
    // Row scaling: the ZMP rows are moments (N m per rad/s²), the others rad/s²; equilibrate so
    // that the condition estimate measures the geometry, not the units.
    for (int i = 0; i < n; ++i) {
        const double s = A_.row(i).cwiseAbs().maxCoeff();
        if (s > 0.0) {
            A_.row(i) /= s;
            B_[i] /= s;
        }
    }
    lu_.compute(A_);
    out_.rcond = lu_.rcond();
    if (!(out_.rcond > params_.min_rcond)) {
        out_.status = ZmpControlStatus::kSingular;
        return out_;
    }
    out_.qdd = -lu_.solve(B_);  // eq. (31)
    const GroundWrench w =
        zmp_model_.wrench(r.stance_foot_link, in.q, in.qd, out_.qdd, in.gravity_m_s2, &out_.tau);
    out_.zmp = zmp_model_.zmp(w);
    out_.status = out_.tau.allFinite() ? ZmpControlStatus::kOk : ZmpControlStatus::kInvalidInput;
    if (out_.status != ZmpControlStatus::kOk) out_.tau.setZero(n);
    return out_;
}

}  // namespace stride::hzd
