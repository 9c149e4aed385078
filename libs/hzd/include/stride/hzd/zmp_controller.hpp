// The steering paper's proposed control law (§4, Fig. 4): ZMP controller (eq. 10–11), swing ankle
// rotation controller (eq. 12–17) and partial joint angles controller (eq. 18–22), with the
// step-start modifications u_c, ξ_xyc (eq. 25–29), stacked into A q̈ + B = 0 (eq. 30), solved
// q̈ = −A⁻¹B (eq. 31), and the torques by Newton–Euler inverse dynamics (eq. 1).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/partial_joint.hpp"
#include "stride/hzd/reference_gait.hpp"
#include "stride/hzd/step_start_polynomial.hpp"
#include "stride/hzd/swing_ankle.hpp"
#include "stride/hzd/zmp_model.hpp"

namespace stride::hzd {

struct ZmpControllerParams {
    SwingAnkleGains swing_ankle;
    PartialJointParams partial_joint;
    /// The step-start modifications u_c, ξ_xyc of eq. (26)–(29). False: the outputs jump at each
    /// impact and the PD laws (16), (21) act on the full post-impact error.
    bool impact_modification_enabled = true;
    /// A q̈ + B = 0 is rejected (status kSingular) when the reciprocal condition estimate of A is
    /// below this: the outputs no longer determine q̈ (dimensionless).
    double min_rcond = 1e-9;

    template <class V>
    void describe(V& v) {
        v.section("swing_ankle", swing_ankle);
        v.section("partial_joint", partial_joint);
        v.flag("impact_modification_enabled", impact_modification_enabled,
               "step-start modifications u_c, xi_xyc of eq. (26)-(29)");
        v.param("min_rcond", min_rcond, {0.0, 1.0}, "1", "A of eq. (30) below this: singular");
    }
};

enum class ZmpControlStatus {
    kOk = 0,
    kInvalidInput,  ///< wrong sizes or non-finite state: no torques (output zeroed)
    kSingular,      ///< A of eq. (30) singular: no torques
};

/// u_s of eq. (44)–(45) and its θ-derivatives: β s³, s = (θ − θ_s)/(θ_f − θ_s), zero for θ ≤ θ_s.
void eventSteeringTerm(const Eigen::VectorXd& beta, double theta_s, double theta_f, double theta,
                       Eigen::VectorXd& value, Eigen::VectorXd& d1, Eigen::VectorXd& d2);

class ZmpController {
  public:
    struct Input {
        Eigen::VectorXd q, qd;  ///< joint positions, velocities (model order)
        common::Side stance = common::Side::kLeft;
        /// A new single support phase begins with this tick (just after the impact): u_c, ξ_xyc are
        /// re-fitted to the present errors (eq. 27). The first tick after construction or after a
        /// stance change always counts as one.
        bool step_started = false;
        /// Gravity in the stance foot frame, (0, 0, −g) for a flat foot on level ground.
        Eigen::Vector3d gravity_m_s2{0.0, 0.0, -model::kStandardGravity_m_s2};
        /// β of the event-based steering term u_s (eq. 43–45) in this stance's Q outputs (size 10;
        /// empty: no steering): the joint rows track y_3cs = u − u^d − u_c − u_s.
        Eigen::VectorXd beta;
    };
    struct Output {
        ZmpControlStatus status = ZmpControlStatus::kInvalidInput;
        Eigen::VectorXd tau;  ///< Γ (Nm, model order)
        Eigen::VectorXd qdd;  ///< q̈ of eq. (31)
        double theta = 0.0, theta_rate = 0.0;
        double phase = 0.0;                                     ///< s of the reference at θ
        Eigen::Vector2d zmp_desired = Eigen::Vector2d::Zero();  ///< ZMP^d(θ), stance frame
        Eigen::Vector2d zmp = Eigen::Vector2d::Zero();  ///< ZMP of (q, q̇, q̈), stance frame
        Eigen::Vector3d xi = Eigen::Vector3d::Zero();   ///< swing foot orientation error
        Eigen::VectorXd y3;                             ///< u − u^d − u_c
        double rcond = 0.0;
    };

    /// Keeps references to model, roles and reference (they must outlive the controller).
    ZmpController(const model::RobotModel& model, const BipedRoles& roles,
                  const ReferenceGait& reference, double sole_height_m,
                  const ZmpControllerParams& params);

    const Output& step(const Input& in);
    const ZmpControllerParams& params() const { return params_; }
    const StepStartPolynomial& jointModification() const { return uc_; }
    const StepStartPolynomial& ankleModification() const { return xic_; }

  private:
    const model::RobotModel& model_;
    const BipedRoles& roles_;
    const ReferenceGait& ref_;
    ZmpControllerParams params_;
    ZmpModel zmp_model_;
    SwingAnkleController ankle_;
    PartialJointController joints_;
    StepStartPolynomial uc_{10}, xic_{2};
    bool have_stance_ = false;
    common::Side last_stance_ = common::Side::kLeft;
    ReferenceSample sample_;
    Eigen::VectorXd hj_, dhj_, ddhj_, us_, us1_, us2_;  // joint rows' reference with u_s
    ZmpAffine zmp_affine_;
    SwingAnkleController::Output ankle_out_;
    PartialJointController::Output joint_out_;
    Eigen::MatrixXd A_;
    Eigen::VectorXd B_;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
    Output out_;
};

}  // namespace stride::hzd
