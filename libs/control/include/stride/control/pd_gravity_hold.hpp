// PD + gravity compensation hold of a torque-controlled robot standing on its feet: the simplest
// torque controller that keeps the adult biped standing (bring-up, the torque path end to end,
// the safe state's contrast), walking_control's controller `pd_gravity`.
//
//   tau = sum_k c_k * ID_k(q, 0, 0, g_k)  +  K_p (q_hold - q)  +  K_d (0 - qd)
//
// The gravity part is that of the fused-angle paper's single support models (§III-A,
// stride::model::FeedForwardTorques): ID_k is the inverse dynamics with support link k (a foot)
// fixed, g_k = R_{k<-trunk}(q) R_{trunk<-world} g the gravity in that link's frame, weighted by the
// support coefficients c_k (normalised; 0.5 / 0.5 standing on both feet). With the estimated trunk
// attitude the gravity direction follows a tilted trunk; without, the trunk is taken as upright.
// The PD part is carried to servo_driver as stiffness and damping (JOINT_CMD MODE_TORQUE), which
// closes it at its 1 kHz on the newest joint state; this object only sets the gains and the
// target. A pure library object: no clock, no LCM.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "stride/model/robot_model.hpp"

namespace stride::control {

struct PdGravityHoldParams {
    std::string trunk_link = "trunk";
    std::vector<std::string> support_links = {"left_foot", "right_foot"};
    /// Joint PD per joint (model order), N m/rad and N m s/rad, >= 0. Empty: zero (gravity only).
    std::vector<double> stiffness_nm_rad;
    std::vector<double> damping_nm_s_rad;
    double gravity_m_s2 = model::kStandardGravity_m_s2;
    bool use_attitude = true;  ///< gravity direction from the trunk attitude; false: upright
};

/// Throws std::invalid_argument naming the field (sizes, negative or non-finite gains, gravity).
void validate(const PdGravityHoldParams& p, int num_joints);

struct PdGravityHoldInput {
    Eigen::VectorXd q;  ///< measured joint positions (model order)
    Eigen::Quaterniond world_from_trunk = Eigen::Quaterniond::Identity();
    Eigen::VectorXd support;  ///< one coefficient per support link (>= 0; normalised)
};

struct PdGravityHoldOutput {
    Eigen::VectorXd position_rad;  ///< PD target: the hold pose
    Eigen::VectorXd velocity_rad_s;
    Eigen::VectorXd feedforward_torque_nm;  ///< gravity compensation
    Eigen::VectorXd stiffness_nm_rad;
    Eigen::VectorXd damping_nm_s_rad;
    /// The whole law evaluated here (for tests and plots; the driver recomputes the PD part).
    Eigen::VectorXd torque_nm;
};

class PdGravityHold {
  public:
    /// `model` must outlive this object. `hold_q`: the pose to hold (model order). Throws
    /// std::invalid_argument / std::out_of_range for bad params or unknown links.
    PdGravityHold(const model::RobotModel& model, PdGravityHoldParams params,
                  const Eigen::VectorXd& hold_q);

    /// `qd` for torque_nm only (may be empty: zero). Throws std::invalid_argument on size errors.
    const PdGravityHoldOutput& step(const PdGravityHoldInput& in,
                                    const Eigen::VectorXd& qd = Eigen::VectorXd());
    const PdGravityHoldOutput& output() const { return out_; }
    /// Gravity torques alone for the given input.
    Eigen::VectorXd gravityTorques(const PdGravityHoldInput& in) const;

  private:
    const model::RobotModel& model_;
    PdGravityHoldParams params_;
    int trunk_ = -1;
    std::vector<int> supports_;
    PdGravityHoldOutput out_;
};

}  // namespace stride::control
