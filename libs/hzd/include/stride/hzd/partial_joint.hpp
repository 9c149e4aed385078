// Partial joint angles controller, steering paper §4.3, eq. (18)–(22) with the step-start
// modification of eq. (29): the 10 outputs u = Q + M1 q2 track u^d(θ) + u_c(θ), written as the
// acceleration constraints W_j q̈ + H_j = 0 (eq. 22).
#pragma once

#include <Eigen/Core>

#include <array>
#include <stdexcept>
#include <vector>

#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/step_start_polynomial.hpp"
#include "stride/hzd/tracking_input.hpp"

namespace stride::hzd {

struct PartialJointParams {
    /// M1 of eq. (19), u = Q + M1 q2, in the order of Q = [q1, q4, ..., q11, q14] (eq. 20): stance
    /// ankle yaw, stance knee, stance hip pitch, roll, yaw, swing hip yaw, roll, pitch, swing
    /// knee, swing ankle yaw (the chain of BipedRoles). Dimensionless (rad/rad), range about
    /// [−10, 10]. It selects which combination of joints absorbs the q2 error and so decides the
    /// stability of the walk (§5–6.1); zero: u = Q, the unstable case of Fig. 5. The angles here
    /// are the URDF's: on the stance leg q_paper = −q_urdf, on the swing leg +q_urdf
    /// (config/robots/adult/robot.yaml), so the paper's M1(6) = 5 (its 6th component, q8 = swing
    /// hip yaw, against q2 = stance ankle roll) is −5 here. On the adult robot's reference that
    /// value diverges (q2 error ×3 per step on the rigid model), as do 0 and −1 (oscillating);
    /// −2 keeps the errors at the Poincaré section within 1e-3 rad over 10 steps
    /// (test_hzd AdultReference.*; hand sweep in libs/hzd/README.md): the default.
    std::vector<double> m1 = {0, 0, 0, 0, 0, -2, 0, 0, 0, 0};
    double kp = 1.0;          ///< K_p of eq. (21), dimensionless
    double kd = 2.0;          ///< K_d of eq. (21), dimensionless (critically damped with K_p = 1)
    double epsilon_s = 0.05;  ///< ε of eq. (21), s (20 rad/s bandwidth)

    template <class V>
    void describe(V& v) {
        v.vector("m1", m1, {-10.0, 10.0}, "rad/rad",
                 "M1 of eq. (19), u = Q + M1 q2, Q order [q1, q4..q11, q14], URDF signs");
        v.param("kp", kp, {0.0, 100.0}, "1", "K_p of eq. (21)");
        v.param("kd", kd, {0.0, 100.0}, "1", "K_d of eq. (21)");
        v.param("epsilon_s", epsilon_s, {1e-3, 1.0}, "s", "epsilon of eq. (21): PD time constant");
    }
};

class PartialJointController {
  public:
    using Input = TrackingInput;
    struct Output {
        Eigen::VectorXd y;       ///< y_3c = u − u^d − u_c (eq. 25)
        Eigen::VectorXd y_rate;  ///< ẏ_3c
        Eigen::MatrixXd Wj;      ///< 10 × n (eq. 22)
        Eigen::VectorXd Hj;      ///< 10
    };

    /// Throws std::invalid_argument unless M1 has the 10 entries of Q.
    explicit PartialJointController(const PartialJointParams& params) : params_(params) {
        if (params_.m1.size() != 10)
            throw std::invalid_argument("PartialJointParams::m1 needs 10 entries (Q of eq. 20)");
    }
    /// The 10 × n matrix C_u with u = C_u q (eq. 19–20).
    Eigen::MatrixXd outputMatrix(const StanceRoles& roles, int n) const;
    /// u − u^d(θ) and its rate without modification (y_3, ẏ_3 of eq. 24, for y_3i, ẏ_3i of eq. 27).
    void error(const Input& in, Eigen::VectorXd& y, Eigen::VectorXd& y_rate) const;
    void step(const Input& in, Output& out) const;
    const PartialJointParams& params() const { return params_; }

  private:
    PartialJointParams params_;
};

}  // namespace stride::hzd
