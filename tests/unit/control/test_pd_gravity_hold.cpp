// PdGravityHold on the adult biped: its gravity torques are those of the single support models
// (FeedForwardTorques) for the upright and for a tilted trunk, the whole law is feed-forward plus
// the joint PD, and bad parameters are refused. (Standing in Bullet on these torques:
// tests/unit/sim/test_adult_world.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stride/control/pd_gravity_hold.hpp"
#include "stride/model/feed_forward_torques.hpp"

namespace stride::control {
namespace {

const std::vector<std::string> kJoints = {
    "left_hip_yaw",     "left_hip_roll",   "left_hip_pitch",   "left_knee_pitch",
    "left_ankle_pitch", "left_ankle_roll", "left_ankle_yaw",   "right_hip_yaw",
    "right_hip_roll",   "right_hip_pitch", "right_knee_pitch", "right_ankle_pitch",
    "right_ankle_roll", "right_ankle_yaw"};

const model::RobotModel& adult() {
    static const model::RobotModel m = model::RobotModel::fromUrdfFile(
        std::string(STRIDE_SOURCE_DIR) + "/config/robots/adult/robot.urdf", kJoints);
    return m;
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

Eigen::VectorXd feedForward(const Eigen::VectorXd& q, const Eigen::Vector2d& c,
                            const Eigen::Vector3d& g_trunk) {
    model::FeedForwardTorqueParams p;
    p.inertial_enabled = false;
    p.gravity_in_trunk_m_s2 = g_trunk;
    const model::FeedForwardTorques ff(adult(), p);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
    return ff.compute(q, zero, zero, c);
}

TEST(PdGravityHold, GravityTorquesAreTheSingleSupportModels) {
    PdGravityHold hold(adult(), {}, halt());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    for (int trial = 0; trial < 5; ++trial) {
        PdGravityHoldInput in;
        in.q = halt();
        for (int i = 0; i < 14; ++i) in.q[i] += u(rng);
        in.support = Eigen::Vector2d(0.3 + 0.1 * trial, 0.7 - 0.1 * trial);
        // A tilted trunk: gravity in its frame is R^T g.
        in.world_from_trunk =
            Eigen::Quaterniond(Eigen::AngleAxisd(u(rng), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(u(rng), Eigen::Vector3d::UnitX()));
        const Eigen::Vector3d g =
            in.world_from_trunk.conjugate() * Eigen::Vector3d(0, 0, -model::kStandardGravity_m_s2);
        const Eigen::VectorXd expected =
            feedForward(in.q, Eigen::Vector2d(in.support[0], in.support[1]), g);
        EXPECT_LT((hold.gravityTorques(in) - expected).norm(), 1e-9 * expected.norm());
    }
    // Upright (use_attitude false) ignores the attitude.
    PdGravityHoldParams p;
    p.use_attitude = false;
    PdGravityHold upright(adult(), p, halt());
    PdGravityHoldInput in;
    in.q = halt();
    in.support = Eigen::Vector2d(1.0, 1.0);  // normalised to 0.5 / 0.5
    in.world_from_trunk = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
    const Eigen::VectorXd expected = feedForward(
        in.q, Eigen::Vector2d(0.5, 0.5), Eigen::Vector3d(0, 0, -model::kStandardGravity_m_s2));
    EXPECT_LT((upright.gravityTorques(in) - expected).norm(), 1e-9 * expected.norm());
    // On both feet in the halt pose the knees carry the robot: flexion torque.
    EXPECT_GT(std::abs(expected[3]), 5.0);
    EXPECT_NEAR(expected[3], expected[10], 1e-9);  // symmetric stance
}

TEST(PdGravityHold, TorqueIsGravityPlusJointPdAboutTheHoldPose) {
    PdGravityHoldParams p;
    p.stiffness_nm_rad.assign(14, 100.0);
    p.damping_nm_s_rad.assign(14, 5.0);
    p.stiffness_nm_rad[3] = 400.0;
    PdGravityHold hold(adult(), p, halt());
    PdGravityHoldInput in;
    in.q = halt();
    in.q[3] += 0.05;
    in.support = Eigen::Vector2d(0.5, 0.5);
    Eigen::VectorXd qd = Eigen::VectorXd::Zero(14);
    qd[3] = 0.2;
    const auto& out = hold.step(in, qd);
    const Eigen::VectorXd g = hold.gravityTorques(in);
    EXPECT_NEAR(out.torque_nm[3], g[3] - 400.0 * 0.05 - 5.0 * 0.2, 1e-9);
    EXPECT_NEAR(out.torque_nm[0], g[0], 1e-9);
    EXPECT_DOUBLE_EQ(out.stiffness_nm_rad[3], 400.0);
    EXPECT_DOUBLE_EQ(out.position_rad[3], halt()[3]);
    EXPECT_LT((out.feedforward_torque_nm - g).norm(), 1e-12);
    EXPECT_EQ(out.velocity_rad_s.norm(), 0.0);
}

TEST(PdGravityHold, BadParametersAndInputsAreRefused) {
    PdGravityHoldParams p;
    p.stiffness_nm_rad.assign(13, 1.0);
    EXPECT_THROW(PdGravityHold(adult(), p, halt()), std::invalid_argument);
    p.stiffness_nm_rad.assign(14, -1.0);
    EXPECT_THROW(PdGravityHold(adult(), p, halt()), std::invalid_argument);
    p = {};
    p.support_links = {"left_foot", "no_such_link"};
    EXPECT_THROW(PdGravityHold(adult(), p, halt()), std::out_of_range);
    EXPECT_THROW(PdGravityHold(adult(), {}, Eigen::VectorXd::Zero(3)), std::invalid_argument);
    PdGravityHold hold(adult(), {}, halt());
    PdGravityHoldInput in;
    in.q = halt();
    in.support = Eigen::Vector3d(1, 0, 0);
    EXPECT_THROW(hold.step(in), std::invalid_argument);
    in.support = Eigen::Vector2d(0, 0);  // no support: no gravity torques
    EXPECT_EQ(hold.step(in).feedforward_torque_nm.norm(), 0.0);
}

}  // namespace
}  // namespace stride::control
