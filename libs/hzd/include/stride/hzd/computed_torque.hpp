// The classical baseline of the steering paper §6.2, eq. (38): PD computed torque on all joints,
//   q̈ = q̈^d − K_d (q̇ − q̇^d) − K_p (q − q^d),   Γ from q̈ by inverse dynamics (eq. 1),
// on the same reference, with the reference modified at each step start as in §4.4 ("in order to
// limit the influence of errors at the beginning of the step, the reference trajectory in (38) is
// also modified"): a fourth-order correction q_c that starts at the post-impact error and vanishes
// from the middle of the step. The classical law tracks a motion, not a path: q^d is the
// reference's nominal time trajectory q^d(t) (t from the step start), and so is q_c (a polynomial
// in t on [0, T/2]); with q^d parametrised by θ the θ row of (38) would be void (θ^d(θ) = θ).
#pragma once

#include <Eigen/Core>

#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/reference_gait.hpp"
#include "stride/hzd/step_start_polynomial.hpp"
#include "stride/model/robot_model.hpp"

namespace stride::hzd {

struct ComputedTorqueParams {
    /// K_p of eq. (38), 1/s². 400: 20 rad/s, the bandwidth of the proposed law's PDs.
    double kp_1_s2 = 400.0;
    /// K_d of eq. (38), 1/s. 40: critically damped with K_p.
    double kd_1_s = 40.0;
    /// The step-start modification of the reference (§6.2). False: (38) on the raw reference.
    bool impact_modification_enabled = true;

    template <class V>
    void describe(V& v) {
        v.param("kp_1_s2", kp_1_s2, {0.0, 1e5}, "1/s^2", "K_p of eq. (38)");
        v.param("kd_1_s", kd_1_s, {0.0, 1e3}, "1/s", "K_d of eq. (38)");
        v.flag("impact_modification_enabled", impact_modification_enabled,
               "step-start modification of the reference (section 6.2)");
    }
};

class ComputedTorqueController {
  public:
    struct Input {
        Eigen::VectorXd q, qd;
        common::Side stance = common::Side::kLeft;
        double time_in_step_s = 0.0;  ///< t since this single support phase began
        bool step_started = false;    ///< as ZmpController::Input::step_started
        Eigen::Vector3d gravity_m_s2{0.0, 0.0, -model::kStandardGravity_m_s2};
    };
    struct Output {
        bool ok = false;  ///< false: invalid input, tau zero
        Eigen::VectorXd tau, qdd;
        Eigen::VectorXd q_desired;  ///< q^d(t) + q_c(t)
        double theta = 0.0;
    };

    ComputedTorqueController(const model::RobotModel& model, const BipedRoles& roles,
                             const ReferenceGait& reference, const ComputedTorqueParams& params);
    const Output& step(const Input& in);
    const ComputedTorqueParams& params() const { return params_; }

  private:
    const model::RobotModel& model_;
    const BipedRoles& roles_;
    const ReferenceGait& ref_;
    ComputedTorqueParams params_;
    StepStartPolynomial qc_;
    bool have_stance_ = false;
    common::Side last_stance_ = common::Side::kLeft;
    TimeSample ts_;
    Output out_;
};

}  // namespace stride::hzd
