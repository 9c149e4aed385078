// Feed-forward joint torques from the single support models of the fused-angle paper (§III-A).
//
//   tau_d = ID_trunk(q, qd, qdd, g = 0) + sum_k c_k * ID_k(q, 0, 0, g_k)
//
// ID_r is the recursive Newton-Euler inverse dynamics with root link r fixed in space. The trunk
// model supplies the inertial torques of the commanded motion; each support model k (a foot, or
// any root link) supplies the gravity torques of the robot standing on it, weighted by the
// commanded support coefficients c_k (normalised to sum to one, "the proportion of the robot's
// weight that is expected to be carried by each root link"). As in the paper, gravity points in a
// fixed direction relative to the trunk in every support model: g_k = R_{k<-trunk}(q) g_trunk.
#pragma once

#include "stride/model/robot_model.hpp"

#include <string>
#include <vector>

namespace stride::model {

struct FeedForwardTorqueParams {
    std::string trunk_link = "trunk";
    /// Root links of the gravity single support models, in the order of the coefficients.
    std::vector<std::string> support_links = {"left_foot", "right_foot"};
    /// Gravity in the trunk frame (upright trunk by default).
    Eigen::Vector3d gravity_in_trunk_m_s2 = Eigen::Vector3d(0.0, 0.0, -kStandardGravity_m_s2);
    bool inertial_enabled = true;  ///< add ID_trunk(q, qd, qdd, 0)
    bool gravity_enabled = true;   ///< add the weighted gravity torques
};

class FeedForwardTorques {
  public:
    /// Keeps a reference to `model`, which must outlive this object. Throws std::out_of_range
    /// for unknown link names.
    FeedForwardTorques(const RobotModel& model, FeedForwardTorqueParams params = {});

    const FeedForwardTorqueParams& params() const { return params_; }
    int numSupports() const { return static_cast<int>(support_roots_.size()); }

    /// Support coefficients are clamped to >= 0 (NaN counts as 0) and normalised to sum to one;
    /// when they sum to zero, no gravity torques are added. Throws std::invalid_argument on size
    /// mismatches.
    Eigen::VectorXd compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& qdd,
                            const Eigen::VectorXd& support_coefficients) const;
    void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                 const Eigen::VectorXd& support_coefficients, Eigen::VectorXd& tau) const;

    /// The gravity part alone for support model k (unweighted), for tests and tuning.
    Eigen::VectorXd supportGravityTorques(int k, const Eigen::VectorXd& q) const;

  private:
    const RobotModel* model_;
    FeedForwardTorqueParams params_;
    int trunk_ = -1;
    std::vector<int> support_roots_;
};

}  // namespace stride::model
