#include "stride/hzd/biped_roles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stride::hzd {
namespace {

// Revolute joints on the path from `link` up to (not including) `stop_link`, from the link up.
std::vector<int> jointsUpTo(const model::RobotModel& m, int link, int stop_link) {
    std::vector<int> out;
    while (link != stop_link) {
        const int j = m.link(link).parent_joint;
        if (j < 0) throw std::invalid_argument("BipedRoles: the feet have no common ancestor");
        const model::JointInfo& ji = m.joints()[static_cast<size_t>(j)];
        if (ji.q_index >= 0) out.push_back(ji.q_index);
        link = ji.parent_link;
    }
    return out;
}

int commonAncestor(const model::RobotModel& m, int a, int b) {
    std::vector<int> up;
    for (int l = a; l >= 0;) {
        up.push_back(l);
        const int j = m.link(l).parent_joint;
        l = j < 0 ? -1 : m.joints()[static_cast<size_t>(j)].parent_link;
    }
    for (int l = b; l >= 0;) {
        if (std::find(up.begin(), up.end(), l) != up.end()) return l;
        const int j = m.link(l).parent_joint;
        l = j < 0 ? -1 : m.joints()[static_cast<size_t>(j)].parent_link;
    }
    throw std::invalid_argument("BipedRoles: the feet have no common ancestor");
}

StanceRoles makeRoles(const model::RobotModel& m, const LegNames& stance, const LegNames& swing) {
    StanceRoles r;
    r.stance_foot_link = m.linkIndex(stance.foot_link);
    r.swing_foot_link = m.linkIndex(swing.foot_link);
    const int top = commonAncestor(m, r.stance_foot_link, r.swing_foot_link);
    std::vector<int> chain = jointsUpTo(m, r.stance_foot_link, top);
    std::vector<int> down = jointsUpTo(m, r.swing_foot_link, top);
    chain.insert(chain.end(), down.rbegin(), down.rend());
    if (chain.size() != 14 || m.numDofs() != 14) {
        throw std::invalid_argument(
            "BipedRoles: the steering paper's controller needs a 14-DOF "
            "biped (foot to foot chain of 14 revolute joints); model '" +
            m.name() + "' has " + std::to_string(m.numDofs()) + " joints, " +
            std::to_string(chain.size()) + " on the chain");
    }
    std::copy(chain.begin(), chain.end(), r.chain.begin());
    r.q2 = m.jointIndex(stance.ankle_roll);
    r.stance_ankle_pitch = m.jointIndex(stance.ankle_pitch);
    r.stance_knee = m.jointIndex(stance.knee);
    r.swing_ankle_pitch = m.jointIndex(swing.ankle_pitch);
    r.swing_ankle_roll = m.jointIndex(swing.ankle_roll);

    // θ = q3 + q4/2 (eq. 8) with the URDF signs: the stance-frame angular velocity of the top
    // link per unit joint rate is ±y for the two pitch joints (the legs are straight at q = 0).
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(m.numDofs());
    const Eigen::MatrixXd J = m.frameJacobian(q0, top, r.stance_foot_link);
    const double sa = J(4, r.stance_ankle_pitch), sk = J(4, r.stance_knee);
    if (std::abs(std::abs(sa) - 1.0) > 1e-6 || std::abs(std::abs(sk) - 1.0) > 1e-6) {
        throw std::invalid_argument(
            "BipedRoles: stance ankle pitch and knee axes must be along "
            "the foot's y axis at q = 0");
    }
    r.theta_coeff = Eigen::VectorXd::Zero(m.numDofs());
    r.theta_coeff[r.stance_ankle_pitch] = std::copysign(1.0, sa);
    r.theta_coeff[r.stance_knee] = 0.5 * std::copysign(1.0, sk);

    // Q = [q1, q4, ..., q11, q14] (eq. 20): the chain without the stance ankle roll and pitch and
    // the swing ankle pitch and roll.
    size_t k = 0;
    for (int idx : chain) {
        if (idx == r.q2 || idx == r.stance_ankle_pitch || idx == r.swing_ankle_pitch ||
            idx == r.swing_ankle_roll)
            continue;
        if (k >= r.Q.size()) throw std::invalid_argument("BipedRoles: ankle joints not on chain");
        r.Q[k++] = idx;
    }
    if (k != r.Q.size()) throw std::invalid_argument("BipedRoles: ankle roles repeat a joint");
    return r;
}

}  // namespace

LegNames LegNames::withPrefix(const std::string& p) {
    return {p + "hip_yaw",     p + "hip_roll",   p + "hip_pitch", p + "knee_pitch",
            p + "ankle_pitch", p + "ankle_roll", p + "ankle_yaw", p + "foot"};
}

BipedRoles::BipedRoles(const model::RobotModel& m, const LegNames& left, const LegNames& right) {
    roles_[0] = makeRoles(m, left, right);
    roles_[1] = makeRoles(m, right, left);

    // E: reflection in the sagittal (x-z) plane. An angular velocity is a pseudovector: its
    // mirror image of a about axis a is ω' = (-a_x, a_y, -a_z), so the mirrored joint's angle is
    // q' = q · (a'·(-a_x, a_y, -a_z)) with a' the partner joint's axis (axes in the common top
    // frame at q = 0, where the URDF frames are aligned).
    const int n = m.numDofs();
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
    const auto poses = m.forwardKinematics(q0);
    auto axisOf = [&](int qi) {
        const model::JointInfo& j = m.dofJoint(qi);
        return Eigen::Vector3d(poses[static_cast<size_t>(j.child_link)].linear() * j.axis);
    };
    const std::array<std::string, 7> l = {left.hip_yaw,  left.hip_roll,    left.hip_pitch,
                                          left.knee,     left.ankle_pitch, left.ankle_roll,
                                          left.ankle_yaw};
    const std::array<std::string, 7> r = {right.hip_yaw,  right.hip_roll,    right.hip_pitch,
                                          right.knee,     right.ankle_pitch, right.ankle_roll,
                                          right.ankle_yaw};
    E_ = Eigen::MatrixXd::Zero(n, n);
    for (size_t k = 0; k < l.size(); ++k) {
        const int a = m.jointIndex(l[k]), b = m.jointIndex(r[k]);
        const Eigen::Vector3d ua = axisOf(a), ub = axisOf(b);
        const double sign = ub.dot(Eigen::Vector3d(-ua.x(), ua.y(), -ua.z()));
        if (std::abs(std::abs(sign) - 1.0) > 1e-6) {
            throw std::invalid_argument("BipedRoles: joints '" + l[k] + "' and '" + r[k] +
                                        "' are not mirror images");
        }
        E_(b, a) = std::copysign(1.0, sign);
        E_(a, b) = std::copysign(1.0, sign);
    }
    if (((E_ * E_) - Eigen::MatrixXd::Identity(n, n)).norm() > 1e-9) {
        throw std::invalid_argument("BipedRoles: the leg names do not cover all 14 joints");
    }
}

}  // namespace stride::hzd
