// PdGravityHold on the adult biped: on one foot its gravity torques are the single support model's
// (FeedForwardTorques) for the upright and for a tilted trunk, on both feet a weight share without
// roll moments; the whole law is feed-forward plus the joint PD, and bad parameters are refused.
// (Standing in Bullet on these torques: tests/unit/sim/test_adult_world.cpp.)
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

PdGravityHoldParams adultParams(
    PdGravityHoldParams::GravityReference ref = PdGravityHoldParams::GravityReference::kAttitude) {
    PdGravityHoldParams p;
    p.sole_below_ankle_m = 0.05925;
    p.gravity_reference = ref;
    return p;
}

// On one foot: the gravity torques of the model rooted at that foot, with the attitude; with the
// foot's vertical (the default) the same as with an attitude that keeps the foot flat.
TEST(PdGravityHold, SingleSupportIsTheModelRootedAtThatFoot) {
    {
        PdGravityHold flat(adult(), adultParams(PdGravityHoldParams::GravityReference::kFeetFlat),
                           halt());
        PdGravityHoldInput in;
        in.q = halt();
        in.q[2] += 0.1;  // left hip: the trunk pitches on the left foot
        in.support = Eigen::Vector2d(1, 0);
        in.world_from_trunk = Eigen::Quaterniond(
            adult()
                .linkPose(in.q, adult().linkIndex("trunk"), adult().linkIndex("left_foot"))
                .linear());  // what keeps the left foot flat
        const Eigen::Vector3d g =
            in.world_from_trunk.conjugate() * Eigen::Vector3d(0, 0, -model::kStandardGravity_m_s2);
        const Eigen::VectorXd expected = feedForward(in.q, Eigen::Vector2d(1, 0), g);
        EXPECT_LT((flat.gravityTorques(in) - expected).norm(), 1e-9 * expected.norm());
    }
    PdGravityHold hold(adult(), adultParams(), halt());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    for (int trial = 0; trial < 6; ++trial) {
        PdGravityHoldInput in;
        in.q = halt();
        for (int i = 0; i < 14; ++i) in.q[i] += u(rng);
        const Eigen::Vector2d c = trial % 2 ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(1, 0);
        in.support = c;
        in.world_from_trunk =
            Eigen::Quaterniond(Eigen::AngleAxisd(u(rng), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(u(rng), Eigen::Vector3d::UnitX()));
        const Eigen::Vector3d g =
            in.world_from_trunk.conjugate() * Eigen::Vector3d(0, 0, -model::kStandardGravity_m_s2);
        const Eigen::VectorXd expected = feedForward(in.q, c, g);
        EXPECT_LT((hold.gravityTorques(in) - expected).norm(), 1e-9 * expected.norm());
    }
}

// On both feet, upright in the halt pose: each foot carries half the weight straight up through
// its sole point, so no ankle or hip has to make a roll moment and the legs mirror each other;
// the weighted single support models instead ask each ankle for half the roll moment of carrying
// the whole robot on one foot.
TEST(PdGravityHold, DoubleSupportSharesTheWeightWithoutRollMoments) {
    PdGravityHold hold(adult(), adultParams(), halt());
    PdGravityHoldInput in;
    in.q = halt();
    in.support = Eigen::Vector2d(0.5, 0.5);
    const Eigen::VectorXd tau = hold.gravityTorques(in);
    for (int s : {0, 7}) {
        EXPECT_LT(std::abs(tau[s + 1]), 0.05) << "hip roll";
        EXPECT_LT(std::abs(tau[s + 5]), 0.05) << "ankle roll";
        EXPECT_LT(std::abs(tau[s + 0]) + std::abs(tau[s + 6]), 1e-6) << "yaw";
    }
    EXPECT_NEAR(tau[3], tau[10], 1e-6);  // knees: half the weight each
    EXPECT_NEAR(tau[2], tau[9], 1e-6);
    EXPECT_LT(tau[3], -5.0);  // extension torque on the bent knees
    // Half the weight on one leg: the knee torque is that of carrying half the robot on a foot.
    const Eigen::VectorXd single = feedForward(
        in.q, Eigen::Vector2d(0.5, 0.5), Eigen::Vector3d(0, 0, -model::kStandardGravity_m_s2));
    EXPECT_NEAR(tau[3], single[3], 0.05 * std::abs(single[3]));
    EXPECT_GT(std::abs(single[5]), 15.0);  // the weighted models' ankle roll: 19 N m
    // Both legs rolled: the CoM moves towards one sole, whose knee then carries more.
    Eigen::VectorXd q = halt();
    q[1] = q[8] = 0.04;    // hip roll
    q[5] = q[12] = -0.04;  // ankle roll: the feet stay parallel to the trunk's floor
    in.q = q;
    const Eigen::VectorXd shifted = hold.gravityTorques(in);
    const int lf = adult().linkIndex("left_foot");
    const double c_y = adult().centerOfMass(q, lf).y();
    const double r_y = adult().linkPose(q, adult().linkIndex("right_foot"), lf).translation().y();
    ASSERT_GT(std::abs(c_y - 0.5 * r_y), 0.005);
    const bool nearer_left = std::abs(c_y) < std::abs(c_y - r_y);
    EXPECT_EQ(shifted[3] < shifted[10], nearer_left);  // the nearer foot's knee: more extension
}

TEST(PdGravityHold, TorqueIsGravityPlusJointPdAboutTheHoldPose) {
    PdGravityHoldParams p = adultParams();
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
    p.support_links = {"left_foot"};
    EXPECT_THROW(PdGravityHold(adult(), p, halt()), std::invalid_argument);
    p.support_links = {"left_foot", "no_such_link"};
    EXPECT_THROW(PdGravityHold(adult(), p, halt()), std::out_of_range);
    EXPECT_THROW(PdGravityHold(adult(), {}, Eigen::VectorXd::Zero(3)), std::invalid_argument);
    PdGravityHold hold(adult(), adultParams(), halt());
    PdGravityHoldInput in;
    in.q = halt();
    in.support = Eigen::Vector3d(1, 0, 0);
    EXPECT_THROW(hold.step(in), std::invalid_argument);
    in.support = Eigen::Vector2d(0, 0);  // no support: no gravity torques
    EXPECT_EQ(hold.step(in).feedforward_torque_nm.norm(), 0.0);
}

TEST(JointGains, EveryJointGetsItsSetsGainsAndAJointNamedTwiceUnknownOrMissingIsRefused) {
    const std::vector<std::string> names = {"a", "b", "c", "d"};
    PdGravityHoldParams p;
    assignJointGains(names, {{{"c", "a"}, 100.0, 2.0}, {{"b"}, 50.0, 1.0}, {{"d"}, 0.0, 0.0}}, p);
    EXPECT_EQ(p.stiffness_nm_rad, (std::vector<double>{100.0, 50.0, 100.0, 0.0}));
    EXPECT_EQ(p.damping_nm_s_rad, (std::vector<double>{2.0, 1.0, 2.0, 0.0}));

    const auto why = [&](const std::vector<JointGainSet>& sets) {
        try {
            PdGravityHoldParams q;
            assignJointGains(names, sets, q);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(why({{{"a", "b", "c", "d", "e"}, 1.0, 0.0}}).find("'e' is not a joint"),
              std::string::npos);
    EXPECT_NE(why({{{"a", "b", "c"}, 1.0, 0.0}, {{"d", "b"}, 1.0, 0.0}}).find("'b' is in two"),
              std::string::npos);
    EXPECT_NE(why({{{"a", "c", "d"}, 1.0, 0.0}}).find("'b' has no gains"), std::string::npos);
    EXPECT_NE(why({}).find("'a' has no gains"), std::string::npos);
}

}  // namespace
}  // namespace stride::control
