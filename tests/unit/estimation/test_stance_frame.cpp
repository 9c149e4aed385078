// StanceFrame on the adult biped: theta of eq. (8) is the virtual stance leg's pitch, the trunk
// pose and twist in the stance frame are the kinematics of the model rooted at the stance foot
// (velocity against a finite difference), the stance foot's orientation follows the attitude
// estimate, and the odometry carries the stance sole from foot to foot at support switches.
#include <gtest/gtest.h>

#include <cmath>

#include "stride/estimation/stance_frame.hpp"

namespace stride::estimation {
namespace {

const std::vector<std::string> kJoints = {
    "left_hip_yaw",     "left_hip_roll",   "left_hip_pitch",   "left_knee_pitch",
    "left_ankle_pitch", "left_ankle_roll", "left_ankle_yaw",   "right_hip_yaw",
    "right_hip_roll",   "right_hip_pitch", "right_knee_pitch", "right_ankle_pitch",
    "right_ankle_roll", "right_ankle_yaw"};
constexpr double kSole = 0.05925;

const model::RobotModel& adult() {
    static const model::RobotModel m = model::RobotModel::fromUrdfFile(
        std::string(STRIDE_SOURCE_DIR) + "/config/robots/adult/robot.urdf", kJoints);
    return m;
}

StanceFrameParams params() {
    StanceFrameParams p;
    p.sole_below_ankle_m = kSole;
    return p;
}

Eigen::VectorXd halt() {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(14);
    for (int s : {0, 7}) {
        q[s + 2] = -0.2;
        q[s + 3] = 0.4;
        q[s + 4] = -0.2;
    }
    return q;
}

StanceFrameInput input(const Eigen::VectorXd& q, stride::common::Side stance) {
    StanceFrameInput in;
    in.q = q;
    in.qd = Eigen::VectorXd::Zero(q.size());
    in.stance = stance;
    return in;
}

TEST(StanceFrame, ThetaIsTheVirtualStanceLegPitch) {
    StanceFrame sf(adult(), params());
    Eigen::VectorXd q = halt();
    EXPECT_NEAR(sf.update(input(q, stride::common::Side::kRight)).theta_rad, 0.0, 1e-12);
    // Right stance: knee 0.6, ankle pitch -0.5 -> theta = -(-0.5 + 0.3) = 0.2, hip ahead.
    q[10] = 0.6;
    q[11] = -0.5;
    auto in = input(q, stride::common::Side::kRight);
    in.qd[10] = 0.4;
    in.qd[11] = -0.6;
    const auto& out = sf.update(in);
    EXPECT_NEAR(out.theta_rad, 0.2, 1e-12);
    EXPECT_NEAR(out.theta_rate_rad_s, 0.4, 1e-12);
    const Eigen::Vector3d hip =
        adult()
            .linkPose(q, adult().linkIndex("right_hip_roll_link"), adult().linkIndex("right_foot"))
            .translation();
    EXPECT_NEAR(std::atan2(hip.x(), hip.z()), out.theta_rad, 1e-12);
    // The left leg's angles do not enter on right stance.
    EXPECT_NEAR(sf.update(input(q, stride::common::Side::kLeft)).theta_rad, 0.0, 1e-12);
}

TEST(StanceFrame, TrunkPoseAndTwistAreTheStanceFootKinematics) {
    StanceFrame sf(adult(), params());
    Eigen::VectorXd q = halt();
    q[3] = 0.7;
    q[4] = -0.3;
    q[5] = 0.05;
    q[2] = -0.4;
    Eigen::VectorXd qd(14);
    for (int i = 0; i < 14; ++i) qd[i] = 0.1 * std::sin(1.0 + i);
    auto in = input(q, stride::common::Side::kLeft);
    in.qd = qd;
    const StanceFrameOutput out = sf.update(in);
    const int trunk = adult().linkIndex("trunk"), foot = adult().linkIndex("left_foot");
    const Eigen::Isometry3d t = adult().linkPose(q, trunk, foot);
    EXPECT_LT((out.base_pos_stance_m - (t.translation() + Eigen::Vector3d(0, 0, kSole))).norm(),
              1e-12);
    EXPECT_LT(out.base_quat_stance.angularDistance(Eigen::Quaterniond(t.linear())), 1e-12);
    // Finite difference of the pose along qd.
    const double h = 1e-6;
    StanceFrame sf2(adult(), params());
    auto in2 = input(q + h * qd, stride::common::Side::kLeft);
    in2.qd = qd;
    const StanceFrameOutput out2 = sf2.update(in2);
    const Eigen::Vector3d v_fd = (out2.base_pos_stance_m - out.base_pos_stance_m) / h;
    EXPECT_LT((v_fd - out.base_vel_stance_m_s).norm(), 1e-5 * (1.0 + v_fd.norm()));
    const Eigen::AngleAxisd d(out2.base_quat_stance * out.base_quat_stance.conjugate());
    const Eigen::Vector3d w_fd = d.axis() * d.angle() / h;
    EXPECT_LT((w_fd - out.base_ang_vel_stance_rad_s).norm(), 1e-5);
}

TEST(StanceFrame, StanceOrientationFollowsTheAttitudeAndOdometryCarriesTheSole) {
    StanceFrame sf(adult(), params());
    const Eigen::VectorXd q = halt();
    auto in = input(q, stride::common::Side::kLeft);
    in.odom_from_trunk = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
    const StanceFrameOutput first = sf.update(in);
    // Odometry origin below the trunk: the left sole 0.095 m to the trunk's left, on the ground.
    EXPECT_NEAR(first.stance_pos_odom_m.z(), 0.0, 1e-12);
    EXPECT_NEAR(first.stance_pos_odom_m.head<2>().norm(), std::hypot(0.095, 0.0), 1e-9);
    EXPECT_LT(first.stance_quat_odom.angularDistance(in.odom_from_trunk), 1e-12);
    EXPECT_EQ(first.support_switches, 0);
    // A step: the legs spread (left foot forward, right foot back), then the support switches
    // to the right foot.
    Eigen::VectorXd q2 = q;
    q2[2] = -0.5;  // left hip pitch
    q2[9] = 0.1;   // right hip pitch
    in.q = q2;
    sf.update(in);  // still on the left foot: its sole does not move
    EXPECT_LT((sf.output().stance_pos_odom_m - first.stance_pos_odom_m).norm(), 1e-12);
    in.stance = stride::common::Side::kRight;
    const StanceFrameOutput second = sf.update(in);
    EXPECT_EQ(second.support_switches, 1);
    const int trunk = adult().linkIndex("trunk");
    const auto sole = [&](const char* link) {
        Eigen::Isometry3d t = adult().linkPose(q2, adult().linkIndex(link), trunk);
        return Eigen::Vector3d(t * Eigen::Vector3d(0, 0, -kSole));
    };
    const Eigen::Vector3d step = in.odom_from_trunk * (sole("right_foot") - sole("left_foot"));
    EXPECT_LT((second.stance_pos_odom_m - first.stance_pos_odom_m - step).norm(), 1e-12);
    EXPECT_GT(step.norm(), 0.2);
}

TEST(StanceFrame, RejectsBadInput) {
    EXPECT_THROW(StanceFrame(adult(),
                             [] {
                                 auto p = params();
                                 p.knee_joint[0] = "no_such_joint";
                                 return p;
                             }()),
                 std::out_of_range);
    StanceFrame sf(adult(), params());
    auto in = input(halt(), stride::common::Side::kLeft);
    in.qd.resize(3);
    EXPECT_THROW(sf.update(in), std::invalid_argument);
}

}  // namespace
}  // namespace stride::estimation
