// The steering paper's joint roles (§2.1, §4.3) on a URDF model: which model joints are the
// paper's q1..q14 for a given stance leg, θ = q3 + q4/2 (eq. 8) as a linear form on q, the
// excluded swing-ankle joints, and the leg-exchange matrix E of the impact map (eq. 7).
//
// The paper numbers the joints along the chain from the stance foot to the swing foot
// (q1..q3 stance ankle, q4 stance knee, q5..q7 stance hip, q8..q10 swing hip, q11 swing knee,
// q12, q13 swing ankle pitch/roll, q14 swing ankle yaw). Here the chain order is read from the
// URDF topology, and the roles that matter (ankle roll q2, ankle pitch q3, knee q4, swing ankle
// pitch/roll q12, q13) from joint names, so any URDF joint order works.
#pragma once

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

#include "stride/common/side.hpp"
#include "stride/model/robot_model.hpp"

namespace stride::hzd {

/// Transition alias: the side type is common::Side (side.hpp).

/// URDF names of one leg's joints and foot link.
struct LegNames {
    std::string hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll, ankle_yaw;
    std::string foot_link;
    /// The `prefix` + hip_yaw, ... convention of the adult robot and the test fixture.
    static LegNames withPrefix(const std::string& prefix);
};

/// Role indices for one stance leg (all indices into the model's q).
struct StanceRoles {
    int stance_foot_link = -1;
    int swing_foot_link = -1;
    /// Model q index of the paper's q1..q14 (chain order from the stance foot, eq. 18–20).
    std::array<int, 14> chain{};
    int q2 = -1;  ///< stance ankle roll: the joint left free by u = Q + M1 q2 (eq. 19)
    int stance_ankle_pitch = -1, stance_knee = -1;
    int swing_ankle_pitch = -1, swing_ankle_roll = -1;  ///< q12, q13 (held by eq. 17)
    /// θ = theta_coeff · q (eq. 8); signs from the URDF axes so that θ grows as the stance hip
    /// moves forward (+x of the stance foot).
    Eigen::VectorXd theta_coeff;
    /// The 10 model indices of Q = [q1, q4..q11, q14] (eq. 20), in that order.
    std::array<int, 10> Q{};
};

class BipedRoles {
  public:
    /// Throws std::invalid_argument naming the problem (missing joint, not a 14-DOF biped chain).
    BipedRoles(const model::RobotModel& model, const LegNames& left, const LegNames& right);

    const StanceRoles& roles(common::Side s) const { return roles_[static_cast<size_t>(s)]; }
    /// Leg exchange E (eq. 7): the mirrored configuration (left ↔ right, roll and yaw angles
    /// negated: a reflection in the sagittal plane), as a signed permutation of q. E·E = I.
    const Eigen::MatrixXd& legExchange() const { return E_; }
    double theta(common::Side s, const Eigen::VectorXd& q) const {
        return roles(s).theta_coeff.dot(q);
    }
    int numDofs() const { return static_cast<int>(E_.rows()); }

  private:
    std::array<StanceRoles, 2> roles_;
    Eigen::MatrixXd E_;
};

}  // namespace stride::hzd
