// Swing ankle rotation controller, steering paper §4.2, eq. (12)–(17) and Appendix A–B: the
// orientation error ξ of the swing foot (eq. 13), its rates (eq. 14) and the two acceleration
// constraints W_s q̈ + H_s = 0 (eq. 17, B.5) of the PD law on ξ_xy (eq. 16, or eq. 28 with the
// step-start modification ξ_xyc).
//
// The paper's "absolute frame" x_s y_s z_s is taken as the stance foot frame: with the stance foot
// flat on level ground they differ by a constant yaw and translation, which leave ξ_xy in the
// stance frame regulating the same roll and pitch of the swing foot. The paper uses frame 13
// (before the swing ankle yaw q14) so that yaw does not enter; here the swing foot link is used,
// whose roll and pitch components differ from frame 13's only by the yaw about an axis that is
// vertical when the foot is flat.
#pragma once

#include <Eigen/Core>

#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/step_start_polynomial.hpp"
#include "stride/hzd/tracking_input.hpp"

namespace stride::hzd {

struct SwingAnkleGains {
    double k1 = 2.0;          ///< K1 of eq. (16), dimensionless (2: critically damped with K2 = 1)
    double k2 = 1.0;          ///< K2 of eq. (16), dimensionless
    double epsilon_s = 0.05;  ///< ε of eq. (16), s: the PD's time constant (20 rad/s bandwidth)

    template <class V>
    void describe(V& v) {
        v.param("k1", k1, {0.0, 100.0}, "1", "K1 of eq. (16)");
        v.param("k2", k2, {0.0, 100.0}, "1", "K2 of eq. (16)");
        v.param("epsilon_s", epsilon_s, {1e-3, 1.0}, "s", "epsilon of eq. (16): PD time constant");
    }
};

/// ξ = ½(s × s^d + n × n^d + a × a^d) (eq. 13) for R = [s n a] and R^d = [s^d n^d a^d]. Equals
/// sin(φ) k for R^d Rᵀ = Rot(k, φ): the rotation error, ≈ φ k for small errors.
Eigen::Vector3d orientationError(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_desired);

class SwingAnkleController {
  public:
    using Input = TrackingInput;
    struct Output {
        Eigen::Vector3d xi = Eigen::Vector3d::Zero();       ///< ξ (eq. 13)
        Eigen::Vector3d xi_rate = Eigen::Vector3d::Zero();  ///< ξ̇ = ω^d − ω (eq. 14)
        Eigen::Matrix<double, 2, Eigen::Dynamic> Ws;        ///< eq. (17)
        Eigen::Vector2d Hs = Eigen::Vector2d::Zero();
    };

    SwingAnkleController(const model::RobotModel& model, const SwingAnkleGains& gains);
    void step(const Input& in, Output& out);

    /// Appendix A as a forward recursion along the foot-to-foot chain: the angular velocity ω and
    /// the part of the angular acceleration of the swing foot that does not depend on q̈ (F_v of
    /// eq. B.3), in the stance foot frame. `Jw` is the swing foot's angular Jacobian at q.
    static void angularRates(const StanceRoles& roles,
                             const Eigen::Matrix<double, 3, Eigen::Dynamic>& Jw,
                             const Eigen::VectorXd& qd, Eigen::Vector3d& omega,
                             Eigen::Vector3d& omega_dot_bias);

    const SwingAnkleGains& gains() const { return gains_; }

  private:
    const model::RobotModel& model_;
    SwingAnkleGains gains_;
    Eigen::VectorXd qd_des_, xc_, xc1_, xc2_;
};

}  // namespace stride::hzd
