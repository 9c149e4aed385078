#include "stride/hzd/hybrid_walker.hpp"

#include <Eigen/Cholesky>

#include <algorithm>

namespace stride::hzd {

HybridWalker::HybridWalker(const model::RobotModel& model, const BipedRoles& roles,
                           const ReferenceGait& reference, const SoleGeometry& sole,
                           const HybridWalkerParams& params)
    : model_(model),
      roles_(roles),
      ref_(reference),
      sole_(sole),
      params_(params),
      zmp_(model, sole.height_m),
      impact_(model) {}

void HybridWalker::dynamics(int stance_link, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& tau, Eigen::VectorXd& qdd) const {
    // M(q) q̈ + b(q, q̇) = Γ with the stance foot fixed (eq. 1).
    const Eigen::Vector3d g(0.0, 0.0, -model::kStandardGravity_m_s2);
    const Eigen::VectorXd b =
        model_.inverseDynamics(stance_link, q, qd, Eigen::VectorXd::Zero(q.size()), g);
    qdd = model_.massMatrix(stance_link, q).ldlt().solve(tau - b);
}

std::vector<HybridStepRecord> HybridWalker::run(Eigen::VectorXd q, Eigen::VectorXd qd,
                                                Stance stance, int steps,
                                                const Controller& controller) const {
    std::vector<HybridStepRecord> records;
    const Eigen::MatrixXd& E = roles_.legExchange();
    const double dt = params_.control_period_s;
    const double h = dt / params_.substeps;
    const Eigen::Vector3d g(0.0, 0.0, -model::kStandardGravity_m_s2);
    Eigen::VectorXd tau, k1q, k1v, k2q, k2v, k3q, k3v, k4q, k4v, qdd;
    for (int step = 0; step < steps; ++step) {
        const StanceRoles& r = roles_.roles(stance);
        HybridStepRecord rec;
        rec.stance = stance;
        const double theta_section = 0.4 * ref_.thetaStart() + 0.6 * ref_.thetaEnd();
        HybridState st;
        st.stance = stance;
        st.step_started = true;
        bool landed = false;
        double prev_theta = r.theta_coeff.dot(q);
        for (double t = 0.0; t < params_.max_step_duration_s; t += dt) {
            st.q = q;
            st.qd = qd;
            st.time_in_step_s = t;
            if (!controller(st, tau)) return records;
            st.step_started = false;
            // Contact quality of this tick (the flat-foot assumption).
            Eigen::VectorXd qdd0;
            dynamics(r.stance_foot_link, q, qd, tau, qdd0);
            const GroundWrench w = zmp_.wrench(r.stance_foot_link, q, qd, qdd0, g);
            rec.min_normal_force_n = std::min(rec.min_normal_force_n, w.force_n.z());
            const Eigen::Vector2d p = zmp_.zmp(w);
            rec.min_zmp_margin_m =
                std::min(rec.min_zmp_margin_m, std::isfinite(p.x()) ? sole_.margin(p) : -1.0);
            for (int sub = 0; sub < params_.substeps; ++sub) {  // RK4, torque held
                dynamics(r.stance_foot_link, q, qd, tau, k1v);
                k1q = qd;
                dynamics(r.stance_foot_link, q + 0.5 * h * k1q, qd + 0.5 * h * k1v, tau, k2v);
                k2q = qd + 0.5 * h * k1v;
                dynamics(r.stance_foot_link, q + 0.5 * h * k2q, qd + 0.5 * h * k2v, tau, k3v);
                k3q = qd + 0.5 * h * k2v;
                dynamics(r.stance_foot_link, q + h * k3q, qd + h * k3v, tau, k4v);
                k4q = qd + h * k3v;
                q += h / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q);
                qd += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
            }
            const double theta = r.theta_coeff.dot(q);
            if (!rec.reached_section && prev_theta < theta_section && theta >= theta_section) {
                rec.reached_section = true;
                rec.q_section = stance == Stance::kRight ? Eigen::VectorXd(E * q) : q;
                rec.qd_section = stance == Stance::kRight ? Eigen::VectorXd(E * qd) : qd;
                rec.theta_rate_section = r.theta_coeff.dot(qd);
            }
            prev_theta = theta;
            // Impact: the swing sole reaches the ground after mid-step.
            if (theta > ref_.thetaMid()) {
                const double lowest =
                    swingCornerHeights(model_, q, r.swing_foot_link, r.stance_foot_link, sole_)
                        .minCoeff();
                if (lowest <= 0.0) {
                    rec.duration_s = t + dt;
                    landed = true;
                    break;
                }
            }
        }
        records.push_back(rec);
        if (!landed) return records;
        ImpactResult imp;
        impact_.compute(q, qd, r.stance_foot_link, r.swing_foot_link, imp);  // eq. (7)
        qd = imp.qd_plus;
        stance = other(stance);
    }
    return records;
}

}  // namespace stride::hzd
