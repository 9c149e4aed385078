#include "stride/hzd/partial_joint.hpp"

namespace stride::hzd {

Eigen::MatrixXd PartialJointController::outputMatrix(const StanceRoles& roles, int n) const {
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(10, n);
    for (int k = 0; k < 10; ++k) {
        C(k, roles.Q[static_cast<size_t>(k)]) = 1.0;           // Q (eq. 20)
        C(k, roles.q2) += params_.m1[static_cast<size_t>(k)];  // + M1 q2 (eq. 19)
    }
    return C;
}

void PartialJointController::error(const Input& in, Eigen::VectorXd& y,
                                   Eigen::VectorXd& y_rate) const {
    const Eigen::MatrixXd C = outputMatrix(*in.roles, static_cast<int>(in.q->size()));
    y = C * (*in.q - *in.h);
    y_rate = C * (*in.qd - *in.dh * in.theta_rate);
}

void PartialJointController::step(const Input& in, Output& out) const {
    const Eigen::MatrixXd C = outputMatrix(*in.roles, static_cast<int>(in.q->size()));
    Eigen::VectorXd uc = Eigen::VectorXd::Zero(10), uc1 = uc, uc2 = uc;
    if (in.modification) in.modification->evaluate(in.theta, uc, uc1, uc2);
    const double td = in.theta_rate;
    // y = C q − C h(θ) − u_c(θ); ẏ = C q̇ − (C h' + u_c') θ̇;
    // ÿ = C q̈ − (C h' + u_c') c_θᵀ q̈ − (C h'' + u_c'') θ̇²   (eq. 9, θ̈ = c_θ · q̈).
    out.y = C * (*in.q - *in.h) - uc;
    const Eigen::VectorXd slope = C * *in.dh + uc1;
    out.y_rate = C * *in.qd - slope * td;
    out.Wj = C - slope * in.roles->theta_coeff.transpose();
    const double kd = params_.kd / params_.epsilon_s;
    const double kp = params_.kp / (params_.epsilon_s * params_.epsilon_s);
    out.Hj = -(C * *in.ddh + uc2) * (td * td) + kd * out.y_rate + kp * out.y;  // eq. (29)
}

}  // namespace stride::hzd
