#include "stride/model/leg_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace stride::model {
namespace {

Eigen::Matrix3d rotX(double a) {
    return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d rotY(double a) {
    return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rotZ(double a) {
    return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

double wrapAngle(double a) {
    a = std::remainder(a, 2.0 * std::numbers::pi);
    return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

// Pitch angle of a sagittal vector (x, z) = |v| (-sin(b), -cos(b)): 0 straight down, positive when
// rotated by +pitch (about +y), i.e. pointing backwards.
double sagittalAngle(double x, double z) {
    return std::atan2(-x, -z);
}

std::string fmt(double v) {
    std::ostringstream os;
    os.precision(6);
    os << v;
    return os.str();
}

}  // namespace

LegJointNames LegJointNames::withPrefix(const std::string& prefix) {
    return LegJointNames{{prefix + "hip_yaw", prefix + "hip_roll", prefix + "hip_pitch",
                          prefix + "knee_pitch", prefix + "ankle_pitch", prefix + "ankle_roll"}};
}

LegKinematics::LegKinematics(const LegGeometry& geometry) : geometry_(geometry) {
    if (!(geometry_.thighLength() > 0.0) || !(geometry_.shankLength() > 0.0)) {
        throw std::invalid_argument("LegKinematics: thigh and shank lengths must be positive");
    }
    alpha_thigh_ = sagittalAngle(geometry_.thigh_xz_m.x(), geometry_.thigh_xz_m.y());
    alpha_shank_ = sagittalAngle(geometry_.shank_xz_m.x(), geometry_.shank_xz_m.y());
}

LegKinematics LegKinematics::fromModel(const RobotModel& model, const LegJointNames& joints,
                                       const LegKinematicsParams& params) {
    const std::string where =
        "LegKinematics (" + params.foot_link + " leg of '" + model.name() + "'): ";
    const int trunk = model.findLink(params.trunk_link);
    const int foot = model.findLink(params.foot_link);
    if (trunk < 0) throw std::runtime_error(where + "no link named '" + params.trunk_link + "'");
    if (foot < 0) throw std::runtime_error(where + "no link named '" + params.foot_link + "'");

    // Movable joints on the URDF path trunk -> foot, in order.
    std::vector<int> path;
    int link = foot;
    while (link != trunk) {
        const int pj = model.link(link).parent_joint;
        if (pj < 0) {
            throw std::runtime_error(where + "link '" + params.foot_link +
                                     "' is not a descendant of '" + params.trunk_link +
                                     "' in the URDF tree");
        }
        const JointInfo& ji = model.joints()[static_cast<size_t>(pj)];
        if (ji.type == JointType::kRevolute) path.push_back(pj);
        link = ji.parent_link;
    }
    std::reverse(path.begin(), path.end());
    std::string found;
    for (int j : path)
        found += (found.empty() ? "" : ", ") + model.joints()[static_cast<size_t>(j)].name;
    bool order_ok = path.size() == 6;
    for (size_t i = 0; order_ok && i < 6; ++i)
        order_ok = model.joints()[static_cast<size_t>(path[i])].name == joints.names[i];
    if (!order_ok) {
        std::string expected;
        for (const auto& n : joints.names) expected += (expected.empty() ? "" : ", ") + n;
        throw std::runtime_error(where + "expected the revolute joints " + expected +
                                 " from trunk to foot, found " + found);
    }

    LegGeometry g;
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.numDofs());
    const std::array<Eigen::Vector3d, 6> expected_axis = {
        Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
        Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
    std::array<Eigen::Vector3d, 6> point;
    for (size_t i = 0; i < 6; ++i) {
        const JointInfo& ji = model.joints()[static_cast<size_t>(path[i])];
        const Eigen::Isometry3d T = model.linkPose(q0, ji.child_link, trunk);
        const Eigen::Vector3d axis = T.linear() * ji.axis;
        const double c = axis.dot(expected_axis[i]);
        if (axis.cross(expected_axis[i]).norm() > params.tolerance) {
            throw std::runtime_error(
                where + "joint '" + ji.name + "' axis in the trunk frame at q = 0 is (" +
                fmt(axis.x()) + ", " + fmt(axis.y()) + ", " + fmt(axis.z()) + "), expected +-" +
                (i == 0               ? "z"
                 : (i == 1 || i == 5) ? "x"
                                      : "y"));
        }
        g.axis_sign[i] = c > 0.0 ? 1.0 : -1.0;
        point[i] = T.translation();
        g.q_index[i] = ji.q_index;
        g.lower_rad[static_cast<int>(i)] = ji.lower_rad;
        g.upper_rad[static_cast<int>(i)] = ji.upper_rad;
    }
    // Roll (along x) and pitch (along y) lines meet iff they have the same z.
    auto require = [&](double dist, const std::string& what) {
        if (std::abs(dist) > params.tolerance) {
            throw std::runtime_error(where + what + " (off by " + fmt(dist) +
                                     " m); the closed-form leg IK needs this, fix the URDF "
                                     "or extend LegKinematics");
        }
    };
    require(point[1].z() - point[2].z(), "hip roll and hip pitch axes do not intersect");
    g.hip_point_m = Eigen::Vector3d(point[2].x(), point[1].y(), point[1].z());
    require(std::hypot(point[0].x() - g.hip_point_m.x(), point[0].y() - g.hip_point_m.y()),
            "hip yaw axis does not pass through the hip roll/pitch intersection");
    require(point[4].z() - point[5].z(), "ankle pitch and ankle roll axes do not intersect");
    const Eigen::Vector3d ankle(point[4].x(), point[5].y(), point[5].z());
    require(ankle.y() - g.hip_point_m.y(),
            "ankle roll axis is laterally offset from the hip roll axis");
    const Eigen::Vector3d knee(point[3].x(), g.hip_point_m.y(), point[3].z());
    g.thigh_xz_m = Eigen::Vector2d(knee.x() - g.hip_point_m.x(), knee.z() - g.hip_point_m.z());
    g.shank_xz_m = Eigen::Vector2d(ankle.x() - knee.x(), ankle.z() - knee.z());
    const Eigen::Isometry3d T_foot = model.linkPose(q0, foot, trunk);
    g.foot_rot0 = T_foot.linear();
    g.sole_from_ankle_m = g.foot_rot0.transpose() * (T_foot * params.sole_in_foot_m - ankle);

    LegKinematics leg(g);
    // Final guard: the closed-form chain must reproduce the full model.
    Eigen::VectorXd q = q0;
    for (int trial = 0; trial < 8; ++trial) {
        Vector6d ql;
        for (int i = 0; i < 6; ++i) ql[i] = std::sin(1.7 * trial + 2.3 * i + 0.4);
        leg.insert(ql, q);
        const Eigen::Isometry3d Tm = model.linkPose(q, foot, trunk);
        const Eigen::Isometry3d Tl = leg.forward(ql);
        const double perr = (Tm * params.sole_in_foot_m - Tl.translation()).norm();
        const double rerr = (Tm.linear() - Tl.linear()).norm();
        if (perr > 10.0 * params.tolerance || rerr > 10.0 * params.tolerance) {
            throw std::runtime_error(where + "closed-form leg model disagrees with the URDF by " +
                                     fmt(perr) + " m / " + fmt(rerr) +
                                     " (rotation) at test angles; the leg structure is not "
                                     "yaw-roll-pitch-pitch-pitch-roll as assumed");
        }
    }
    return leg;
}

Eigen::Vector3d LegKinematics::anklePoint(const Vector6d& q) const {
    const auto& g = geometry_;
    const auto& s = g.axis_sign;
    const Eigen::Matrix3d Rhip = rotZ(s[0] * q[0]) * rotX(s[1] * q[1]);
    const double p2 = s[2] * q[2];
    const double p3 = p2 + s[3] * q[3];
    const Eigen::Vector3d t(g.thigh_xz_m.x(), 0.0, g.thigh_xz_m.y());
    const Eigen::Vector3d sh(g.shank_xz_m.x(), 0.0, g.shank_xz_m.y());
    return g.hip_point_m + Rhip * (rotY(p2) * t + rotY(p3) * sh);
}

Eigen::Isometry3d LegKinematics::forward(const Vector6d& q) const {
    // Product of exponentials with the axes at q = 0 (z, x, y through H; y through the knee;
    // y, x through A): R = Rz Rx Ry(sum of pitches) Rx R0.
    const auto& g = geometry_;
    const auto& s = g.axis_sign;
    const Eigen::Matrix3d Rhip = rotZ(s[0] * q[0]) * rotX(s[1] * q[1]);
    const double p4 = s[2] * q[2] + s[3] * q[3] + s[4] * q[4];
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Rhip * rotY(p4) * rotX(s[5] * q[5]) * g.foot_rot0;
    T.translation() = anklePoint(q) + T.linear() * g.sole_from_ankle_m;
    return T;
}

LegIkResult LegKinematics::inverse(const Eigen::Isometry3d& sole_in_trunk) const {
    // The ankle roll has two solutions (hip "above" or "below" the ankle in the foot frame, i.e.
    // the leg-foot angle beyond 90 deg). Prefer the one inside the joint limits, then the one with
    // the smaller angles; the hip-above one wins every ordinary standing or walking pose.
    const LegIkResult a = solve(sole_in_trunk, 1.0);
    const LegIkResult b = solve(sole_in_trunk, -1.0);
    if (a.within_limits != b.within_limits) return a.within_limits ? a : b;
    return a.q.squaredNorm() <= b.q.squaredNorm() + 1e-12 ? a : b;
}

LegIkResult LegKinematics::solve(const Eigen::Isometry3d& sole_in_trunk, double branch) const {
    const auto& g = geometry_;
    const auto& s = g.axis_sign;
    LegIkResult r;
    const Eigen::Matrix3d& Rt = sole_in_trunk.linear();
    const Eigen::Vector3d ankle = sole_in_trunk.translation() - Rt * g.sole_from_ankle_m;
    // R' = Rz Rx Ry(P) Rx(t5): the foot orientation without its zero-pose rotation.
    const Eigen::Matrix3d Rp = Rt * g.foot_rot0.transpose();
    // Hip seen from the ankle in the R' frame: v = Rx(-t5) w with w in the sagittal plane.
    const Eigen::Vector3d v = Rp.transpose() * (g.hip_point_m - ankle);
    const double t5 = std::atan2(branch * v.y(), branch * v.z());
    const double wz = branch * std::hypot(v.y(), v.z());
    const double wx = v.x();

    // Knee from the triangle: d^2 = L1^2 + L2^2 + 2 L1 L2 cos(t3 + a2 - a1). Branch: thigh-shank
    // angle t3 + a2 - a1 >= 0, the knee bent forwards of the collinear (maximum reach) pose.
    const double L1 = g.thighLength();
    const double L2 = g.shankLength();
    const double d = std::hypot(wx, wz);
    const double d_min = std::abs(L1 - L2);
    const double d_max = L1 + L2;
    const double d_used = std::clamp(d, d_min, d_max);
    r.reachable = d >= d_min - 1e-12 && d <= d_max + 1e-12;
    r.reach_error_m = d - d_used;
    const double c = std::clamp((d_used * d_used - L1 * L1 - L2 * L2) / (2.0 * L1 * L2), -1.0, 1.0);
    const double delta = std::acos(c);
    const double t3 = delta - (alpha_shank_ - alpha_thigh_);

    // Ankle pitch: -w = Ry(-t4) u with u = Ry(-t3) thigh + shank (sagittal vectors).
    const double ct = std::cos(t3), st = std::sin(t3);
    const Eigen::Vector2d& th = g.thigh_xz_m;
    // Ry(-t3) applied to (x, z): x' = x cos - z sin, z' = x sin + z cos.
    const double ux = th.x() * ct - th.y() * st + g.shank_xz_m.x();
    const double uz = th.x() * st + th.y() * ct + g.shank_xz_m.y();
    const double t4 = sagittalAngle(ux, uz) - sagittalAngle(-wx, -wz);

    // Hip: Rz(t0) Rx(t1) Ry(P) = R' Rx(-t5), decomposed as ZXY Euler angles.
    const Eigen::Matrix3d M = Rp * rotX(-t5);
    const double t1 = std::asin(std::clamp(M(2, 1), -1.0, 1.0));
    const double t0 = std::atan2(-M(0, 1), M(1, 1));
    const double P = std::atan2(-M(2, 0), M(2, 2));
    const double t2 = P - t3 - t4;

    const std::array<double, 6> theta{t0, t1, t2, t3, t4, t5};
    for (int i = 0; i < 6; ++i) {
        r.q[i] = wrapAngle(s[static_cast<size_t>(i)] * theta[static_cast<size_t>(i)]);
        if (r.q[i] < g.lower_rad[i] - 1e-12 || r.q[i] > g.upper_rad[i] + 1e-12)
            r.within_limits = false;
    }
    return r;
}

Vector6d LegKinematics::extract(const Eigen::VectorXd& q_full) const {
    Vector6d q;
    for (int i = 0; i < 6; ++i) {
        const int k = geometry_.q_index[static_cast<size_t>(i)];
        if (k < 0 || k >= q_full.size()) {
            throw std::out_of_range(
                "LegKinematics::extract: leg joint index not in the joint vector");
        }
        q[i] = q_full[k];
    }
    return q;
}

void LegKinematics::insert(const Vector6d& q_leg, Eigen::VectorXd& q_full) const {
    for (int i = 0; i < 6; ++i) {
        const int k = geometry_.q_index[static_cast<size_t>(i)];
        if (k < 0 || k >= q_full.size()) {
            throw std::out_of_range(
                "LegKinematics::insert: leg joint index not in the joint vector");
        }
        q_full[k] = q_leg[i];
    }
}

}  // namespace stride::model
