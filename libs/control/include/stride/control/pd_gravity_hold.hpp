// PD + gravity compensation hold of a torque-controlled robot standing on its feet: the simplest
// torque controller that keeps the adult biped standing (bring-up, the torque path end to end,
// the safe state's contrast), walking_control's controller `pd_gravity`.
//
//   tau = tau_g(q)  +  K_p (q_hold - q)  +  K_d (0 - qd)
//
// tau_g holds the robot statically on its feet. On one foot (support (1, 0) or (0, 1)) it is the
// gravity torque of the model rooted at that foot, ID_k(q, 0, 0, g_k) with g_k = R_{k<-trunk}(q)
// R_{trunk<-world} g. On both feet it is a static equilibrium in which the second foot carries a
// vertical force f at its sole point, the share of the weight that puts the resultant of the two
// sole forces under the CoM (projected on the line between the soles, clamped to [0, m g]):
//   tau_1 = ID_1(q, 0, 0, g_1) - J_2(q)^T f_2,  J_2 the point Jacobian of sole 2 in frame 1,
// and tau_g = (tau_1 + tau_2) / 2 with tau_2 the same rooted on foot 2: the moment left when the
// CoM is off the line between the soles (fore-aft, which the long feet take) is shared by the
// feet, and neither foot has to make a roll moment about its ankle. (The fused-angle paper's
// weighted sum of the two single support models, stride::model::FeedForwardTorques, asks each foot
// for half the roll moment of carrying the whole robot: 19 N m on the adult's 0.08 m wide sole, a
// centre of pressure 9.5 cm out, which rolls the feet onto their edges.) The gravity direction is
// that of the foot on the ground by default (PdGravityHoldParams::gravity_reference). The PD part
// is carried to servo_driver as stiffness and damping (JOINT_CMD MODE_TORQUE), which closes it at
// its 1 kHz on the newest joint state; this object only sets the gains and the target. A pure
// library object: no clock, no LCM.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "stride/model/robot_model.hpp"

namespace stride::control {

struct PdGravityHoldParams {
    std::string trunk_link = "trunk";
    /// The two feet: [0] and [1] of the support coefficients.
    std::vector<std::string> support_links = {"left_foot", "right_foot"};
    double sole_below_ankle_m = 0.0;  ///< sole point (0, 0, -this) in each foot link frame
    /// Joint PD per joint (model order), N m/rad and N m s/rad, >= 0. Empty: zero (gravity only).
    std::vector<double> stiffness_nm_rad;
    std::vector<double> damping_nm_s_rad;
    double gravity_m_s2 = model::kStandardGravity_m_s2;
    /// Where the gravity direction comes from. kFeetFlat (default): vertical to the (first) foot
    /// on the ground, from the kinematics, exact while the sole is flat and without the lag of an
    /// attitude estimate (the estimate's ~0.5 s lag fed into the gravity torques, which then act
    /// like a delayed tipping stiffness, made the standing adult robot rock at ~1 Hz and fall).
    /// kAttitude: from the trunk attitude of the input. kUprightTrunk: the trunk taken as upright.
    enum class GravityReference { kFeetFlat, kAttitude, kUprightTrunk };
    GravityReference gravity_reference = GravityReference::kFeetFlat;
};

/// Throws std::invalid_argument naming the field (sizes, negative or non-finite gains, gravity).
void validate(const PdGravityHoldParams& p, int num_joints);

/// The joint PD of a set of joints (walking_control.pd_gravity.gains: one entry).
struct JointGainSet {
    std::vector<std::string> joints;
    double stiffness_nm_rad = 0.0;
    double damping_nm_s_rad = 0.0;
    template <class V>
    void describe(V& v) {
        v.param("stiffness_nm_rad", stiffness_nm_rad, {0.0, 1e4}, "N m/rad", "joint P gain");
        v.param("damping_nm_s_rad", damping_nm_s_rad, {0.0, 1e3}, "N m s/rad", "joint D gain");
    }
};

/// Sets p.stiffness_nm_rad and p.damping_nm_s_rad (in `joint_names` order) from gain sets that
/// name every joint exactly once. Throws std::invalid_argument naming the joint that is not one of
/// `joint_names`, is in two sets, or in none.
void assignJointGains(const std::vector<std::string>& joint_names,
                      const std::vector<JointGainSet>& sets, PdGravityHoldParams& p);

struct PdGravityHoldInput {
    Eigen::VectorXd q;  ///< measured joint positions (model order)
    Eigen::Quaterniond world_from_trunk = Eigen::Quaterniond::Identity();
    /// Per foot, > 0: on it. Both: double support (the weight shared as above); one: single
    /// support on that foot; none: no gravity torques.
    Eigen::VectorXd support;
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
    // Gravity torques rooted on foot k with the other foot carrying other_share of the weight.
    Eigen::VectorXd rootedOn(int k, const Eigen::VectorXd& q, const Eigen::Vector3d& g_trunk,
                             double other_share) const;

    const model::RobotModel& model_;
    PdGravityHoldParams params_;
    int trunk_ = -1;
    std::vector<int> supports_;
    PdGravityHoldOutput out_;
};

}  // namespace stride::control
