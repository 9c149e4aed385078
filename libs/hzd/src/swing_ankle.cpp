#include "stride/hzd/swing_ankle.hpp"

namespace stride::hzd {

Eigen::Vector3d orientationError(const Eigen::Matrix3d& R, const Eigen::Matrix3d& Rd) {
    return 0.5 * (R.col(0).cross(Rd.col(0)) + R.col(1).cross(Rd.col(1)) +
                  R.col(2).cross(Rd.col(2)));  // eq. (13)
}

SwingAnkleController::SwingAnkleController(const model::RobotModel& model,
                                           const SwingAnkleGains& gains)
    : model_(model), gains_(gains) {}

void SwingAnkleController::angularRates(const StanceRoles& roles,
                                        const Eigen::Matrix<double, 3, Eigen::Dynamic>& Jw,
                                        const Eigen::VectorXd& qd, Eigen::Vector3d& omega,
                                        Eigen::Vector3d& bias) {
    // (A.1) in the stance frame: ω_j = ω_{j−1} + q̇_j z_j and ω̇_j = ω̇_{j−1} + q̈_j z_j +
    // ω_{j−1} × q̇_j z_j, with z_j the joint axis (a column of the angular Jacobian). Dropping q̈
    // leaves the bias Σ ω_{j−1} × q̇_j z_j.
    omega.setZero();
    bias.setZero();
    for (int j : roles.chain) {
        const Eigen::Vector3d wj = Jw.col(j) * qd[j];
        bias += omega.cross(wj);
        omega += wj;
    }
}

void SwingAnkleController::step(const Input& in, Output& out) {
    const StanceRoles& r = *in.roles;
    const Eigen::VectorXd& q = *in.q;
    const Eigen::VectorXd& qd = *in.qd;
    const int n = static_cast<int>(q.size());
    const Eigen::Matrix3d R = model_.linkPose(q, r.swing_foot_link, r.stance_foot_link).linear();
    const Eigen::Matrix3d Rd =
        model_.linkPose(*in.h, r.swing_foot_link, r.stance_foot_link).linear();
    const Eigen::Matrix<double, 3, Eigen::Dynamic> Jw =
        model_.frameJacobian(q, r.swing_foot_link, r.stance_foot_link).bottomRows<3>();
    const Eigen::Matrix<double, 3, Eigen::Dynamic> Jwd =
        model_.frameJacobian(*in.h, r.swing_foot_link, r.stance_foot_link).bottomRows<3>();
    qd_des_ = *in.dh * in.theta_rate;  // eq. (9)
    Eigen::Vector3d w, b, wd, bd;
    angularRates(r, Jw, qd, w, b);
    angularRates(r, Jwd, qd_des_, wd, bd);
    out.xi = orientationError(R, Rd);
    out.xi_rate = wd - w;  // eq. (14)

    // ξ̈ = ω̇^d − ω̇ with ω̇ = J_w q̈ + b (B.2) and ω̇^d = J_w^d (h'' θ̇² + h' θ̈) + b^d, θ̈ = c_θ·q̈.
    Eigen::Matrix<double, 3, Eigen::Dynamic> Wfull =
        (Jwd * *in.dh) * r.theta_coeff.transpose() - Jw;
    Eigen::Vector3d Hfull = Jwd * *in.ddh * (in.theta_rate * in.theta_rate) + bd - b;
    // ξ_xyc, its θ derivatives (eq. 28): ξ̇_c = ξ_c' θ̇, ξ̈_c = ξ_c'' θ̇² + ξ_c' θ̈.
    xc_.setZero(2);
    xc1_.setZero(2);
    xc2_.setZero(2);
    if (in.modification) in.modification->evaluate(in.theta, xc_, xc1_, xc2_);
    const double k1 = gains_.k1 / gains_.epsilon_s;
    const double k2 = gains_.k2 / (gains_.epsilon_s * gains_.epsilon_s);
    out.Ws.resize(2, n);
    out.Ws = Wfull.topRows<2>() - xc1_ * r.theta_coeff.transpose();
    const Eigen::Vector2d e = out.xi.head<2>() - xc_;
    const Eigen::Vector2d ed = out.xi_rate.head<2>() - xc1_ * in.theta_rate;
    out.Hs = Hfull.head<2>() - xc2_ * (in.theta_rate * in.theta_rate) + k1 * ed + k2 * e;  // (B.1)
}

}  // namespace stride::hzd
