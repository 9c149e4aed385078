// The adult-size torque-controlled biped in the Bullet world: loaded from robot.yaml, standing on
// the four corners of each sole under PD + gravity compensation torques (joint torque mode), the
// drives' damping mode against a limp robot, and the rigid vs the soft ground (§6.3 of the
// steering paper): penetration ~0 on rigid ground, weight / (corners x stiffness) on soft ground.
#include <gtest/gtest.h>

#include "sim_test_util.hpp"
#include "stride/control/pd_gravity_hold.hpp"
#include "stride/model/robot_model.hpp"
#include "stride/sim/initial_motion.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace stride::sim;

namespace {

const std::string kAdultDir = std::string(STRIDE_SOURCE_DIR) + "/config/robots/adult";

const RobotConfig& adultConfig() {
    static const RobotConfig rc = loadRobotConfig(kAdultDir + "/robot.yaml");
    return rc;
}

WorldParams adultParams() {
    return worldParamsFromRobotConfig(adultConfig());
}

// stride::control::PdGravityHold about the halt pose (the double support gravity torques with the
// feet's vertical, the joint PD), applied as joint torques at every physics step, as servo_driver
// would on the newest joint state.
class PdGravityStand {
  public:
    PdGravityStand()
        : model_(stride::model::RobotModel::fromUrdfFile(adultConfig().urdf_path,
                                                         adultConfig().joint_names)),
          hold_(model_, params(),
                Eigen::Map<const Eigen::VectorXd>(
                    adultConfig().halt_positions_rad.data(),
                    static_cast<Eigen::Index>(adultConfig().halt_positions_rad.size()))) {}

    std::vector<ServoCommand> commands(const World& w) {
        const auto servo = w.servos();
        const auto n = static_cast<Eigen::Index>(servo.size());
        stride::control::PdGravityHoldInput in;
        in.q.resize(n);
        Eigen::VectorXd qd(n);
        for (Eigen::Index j = 0; j < n; ++j) {
            in.q[j] = servo[static_cast<std::size_t>(j)].position_rad;
            qd[j] = servo[static_cast<std::size_t>(j)].velocity_rad_s;
        }
        in.world_from_trunk = w.truth().base_quat;
        in.support = Eigen::Vector2d(0.5, 0.5);
        const auto& out = hold_.step(in, qd);
        std::vector<ServoCommand> cmd(servo.size());
        for (std::size_t j = 0; j < servo.size(); ++j) {
            cmd[j].mode = ServoMode::kTorque;
            cmd[j].torque_enabled = true;
            cmd[j].torque_nm = out.torque_nm[static_cast<Eigen::Index>(j)];
        }
        return cmd;
    }

  private:
    static stride::control::PdGravityHoldParams params() {
        stride::control::PdGravityHoldParams p;
        p.gravity_m_s2 = 9.81;  // the world's
        p.sole_below_ankle_m = adultConfig().sole_below_ankle_m;
        for (const std::string& name : adultConfig().joint_names) {
            const bool yaw = name.find("ankle_yaw") != std::string::npos;
            const bool ankle = name.find("ankle") != std::string::npos;
            p.stiffness_nm_rad.push_back(yaw ? 50.0 : ankle ? 300.0 : 600.0);
            p.damping_nm_s_rad.push_back(yaw ? 0.5 : ankle ? 6.0 : 12.0);
        }
        return p;
    }
    stride::model::RobotModel model_;
    stride::control::PdGravityHold hold_;
};

// Steps `seconds` under the stand controller; returns the lowest trunk height seen.
double stand(World& w, PdGravityStand& c, double seconds) {
    double lowest = w.truth().base_pos_m.z();
    const int steps = static_cast<int>(std::lround(seconds / w.timeStep_s()));
    for (int i = 0; i < steps; ++i) {
        w.setServoCommand(c.commands(w));
        w.step();
        lowest = std::min(lowest, w.truth().base_pos_m.z());
    }
    return lowest;
}

// Mean height of the eight sole corners over `seconds` (negative: penetration).
double meanCornerHeight(World& w, PdGravityStand& c, double seconds) {
    double sum = 0.0;
    int n = 0;
    const int steps = static_cast<int>(std::lround(seconds / w.timeStep_s()));
    for (int i = 0; i < steps; ++i) {
        w.setServoCommand(c.commands(w));
        w.step();
        for (const auto& f : w.truth().feet) {
            for (double h : f.corner_height_m) {
                sum += h;
                ++n;
            }
        }
    }
    return sum / n;
}

}  // namespace

TEST(AdultWorld, LoadsAsATorqueRobotWithTheHaltPoseOnTheFloor) {
    const RobotConfig& rc = adultConfig();
    EXPECT_EQ(rc.name, "adult");
    EXPECT_EQ(rc.control_mode, ServoMode::kTorque);
    ASSERT_EQ(rc.joint_names.size(), 14u);
    ASSERT_EQ(rc.safe_damping_nm_s_rad.size(), 14u);
    World w(adultParams());
    EXPECT_NEAR(w.totalMass(), 40.752, 1e-9);
    EXPECT_NEAR(w.totalMass(), rc.total_mass_kg, 1e-9);
    const Truth t = w.truth();
    EXPECT_FALSE(t.fallen);
    for (const auto& f : t.feet) {
        EXPECT_NEAR(f.sole_pos_m.z(), 0.0, 1e-9);
        for (double h : f.corner_height_m) EXPECT_NEAR(h, 0.0, 1e-9);
    }
    // Hip height in the halt pose: 2 x 0.392 cos(0.2) + 0.05925.
    EXPECT_NEAR(t.base_pos_m.z(), 2.0 * 0.392 * std::cos(0.2) + 0.05925, 1e-6);
    // The power-on command of a torque robot is its drives' damping mode.
    for (std::size_t j = 0; j < 14; ++j) {
        EXPECT_EQ(rc.haltCommands()[j].mode, ServoMode::kDamping);
        EXPECT_GT(rc.haltCommands()[j].damping_nm_s_rad, 0.0);
    }
}

// The sole corners of the truth are those of the paper's foot (Lp x lp, l1 below the ankle).
TEST(AdultWorld, FootCornersAreTheSoleCorners) {
    World w(adultParams());
    const Truth t = w.truth();
    for (const auto& f : t.feet) {
        const Eigen::Isometry3d foot = w.linkPose(&f == &t.feet[0] ? "left_foot" : "right_foot");
        const double x[4] = {-0.0835, 0.1235, 0.1235, -0.0835}, y[4] = {-0.04, -0.04, 0.04, 0.04};
        for (std::size_t c = 0; c < 4; ++c) {
            const Eigen::Vector3d local = foot.inverse() * f.corner_pos_m[c];
            EXPECT_NEAR(local.x(), x[c], 1e-9);
            EXPECT_NEAR(local.y(), y[c], 1e-9);
            EXPECT_NEAR(local.z(), -0.05925, 1e-9);
        }
    }
}

// THE standing test: PD + gravity compensation torques hold the robot for 3 s, each foot flat on
// its four corners, the weight on the feet, nothing sliding, the torques inside the limits.
TEST(AdultWorld, StandsOnItsFourCornersUnderPdAndGravityTorques) {
    World w(adultParams());
    PdGravityStand c;
    const Truth t0 = w.truth();
    stand(w, c, 1.0);  // settle
    double max_corner = 0.0, max_tilt = 0.0, max_slide = 0.0, max_torque_ratio = 0.0;
    int min_points = 4;
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    const int steps = 2000;
    for (int i = 0; i < steps; ++i) {
        const auto cmd = c.commands(w);
        for (std::size_t j = 0; j < cmd.size(); ++j)
            max_torque_ratio =
                std::max(max_torque_ratio,
                         std::abs(cmd[j].torque_nm) / adultConfig().servos[j].max_torque_nm);
        w.setServoCommand(cmd);
        w.step();
        const Truth t = w.truth();
        ASSERT_FALSE(t.fallen) << "fell at " << t.time_s << " s";
        for (std::size_t f = 0; f < 2; ++f) {
            min_points = std::min(min_points, t.feet[f].contact_points);
            for (double h : t.feet[f].corner_height_m)
                max_corner = std::max(max_corner, std::abs(h));
            max_slide = std::max(max_slide,
                                 (t.feet[f].sole_pos_m - t0.feet[f].sole_pos_m).head<2>().norm());
            force += t.feet[f].force_n / steps;
        }
        max_tilt = std::max(max_tilt, t.base_quat.angularDistance(Eigen::Quaterniond::Identity()));
    }
    const Truth t = w.truth();
    std::cout << "[ adult stand ] trunk " << t0.base_pos_m.z() << " -> " << t.base_pos_m.z()
              << " m, max |corner height| " << max_corner * 1e3 << " mm, min contact points "
              << min_points << ", max tilt " << max_tilt << " rad, max slide " << max_slide * 1e3
              << " mm, max |torque| / limit " << max_torque_ratio << "\n";
    EXPECT_EQ(min_points, 4);  // box on box: the four sole corners
    EXPECT_LT(max_corner, 1e-3);
    EXPECT_LT(max_slide, 1e-3);
    EXPECT_LT(max_tilt, 0.02);
    EXPECT_LT(std::abs(t.base_pos_m.z() - t0.base_pos_m.z()), 0.01);
    EXPECT_NEAR(force.z(), w.totalMass() * 9.81, 0.01 * w.totalMass() * 9.81);
    EXPECT_LT(max_torque_ratio, 1.0);
}

// Torque mode applies the commanded torque up to the limit; a zero-torque robot falls limp while
// the drives' damping mode (the power-on and safe state) lowers it slowly.
TEST(AdultWorld, DampingModeSinksSlowlyWhereALimpRobotCollapses) {
    const auto drop_after = [](bool damping, double seconds) {
        World w(adultParams());
        auto cmd = adultConfig().haltCommands();  // damping mode
        if (!damping) {
            for (auto& c : cmd) {
                c.mode = ServoMode::kTorque;
                c.torque_nm = 0.0;
            }
        }
        w.setServoCommand(cmd);
        const double z0 = w.truth().base_pos_m.z();
        w.step(static_cast<int>(std::lround(seconds / w.timeStep_s())));
        return z0 - w.truth().base_pos_m.z();
    };
    const double limp = drop_after(false, 0.4), damped = drop_after(true, 0.4);
    std::cout << "[ adult damping ] trunk drop in 0.4 s: zero torque " << limp * 1e3
              << " mm, damping mode " << damped * 1e3 << " mm\n";
    EXPECT_GT(limp, 0.05);
    EXPECT_LT(damped, 0.2 * limp);
    EXPECT_GE(damped, 0.0);
}

TEST(AdultWorld, RigidGroundHasNoPenetrationAndSoftGroundSinksByWeightOverStiffness) {
    PdGravityStand c;
    World rigid(adultParams());
    EXPECT_EQ(rigid.groundModel(), GroundModel::kRigid);
    stand(rigid, c, 1.0);
    const double rigid_h = meanCornerHeight(rigid, c, 0.5);

    WorldParams p = adultParams();
    p.contact.ground_model = GroundModel::kSoft;
    p.contact.soft_stiffness_n_m = 2.0e4;
    p.contact.soft_damping_n_s_m = 6.0e2;
    World soft(p);
    stand(soft, c, 1.5);
    const double soft_h = meanCornerHeight(soft, c, 0.5);
    // Eight corners share the weight in double support.
    const double expected = soft.totalMass() * 9.81 / (8.0 * p.contact.soft_stiffness_n_m);
    std::cout << "[ ground ] mean corner height: rigid " << rigid_h * 1e3 << " mm, soft "
              << soft_h * 1e3 << " mm (weight / (8 k) = " << expected * 1e3 << " mm)\n";
    EXPECT_LT(std::abs(rigid_h), 2e-4);
    EXPECT_NEAR(-soft_h, expected, 0.1 * expected);
    EXPECT_FALSE(soft.truth().fallen);

    // Switching at run time (a scenario's ground event) changes the sinking the same way.
    rigid.setGroundModel(GroundModel::kSoft);
    EXPECT_EQ(rigid.groundModel(), GroundModel::kSoft);
    stand(rigid, c, 1.0);
    const double switched = meanCornerHeight(rigid, c, 0.5);
    const double expected_default =
        rigid.totalMass() * 9.81 / (8.0 * ContactParams{}.soft_stiffness_n_m);
    EXPECT_NEAR(-switched, expected_default, 0.1 * expected_default);
}

// The start in motion (WorldParams::initial_motion, sim.initial_state of
// config/overlays/adult_walk_start.yaml: the reference gait's post-impact state): the stance
// (left) foot flat on the floor and at rest, the trunk moving as the leg kinematics say (libs/model
// Jacobian with the foot fixed), the joints at the given rates; the hold keeps the state until a
// torque command.
TEST(AdultWorld, PlaceOnFootStartsTheWalkWithTheStanceFootAtRest) {
    WorldParams wp = adultParams();
    const auto section = stride::common::Config::loadFile(std::string(STRIDE_SOURCE_DIR) +
                                                          "/config/overlays/adult_walk_start.yaml")
                             .section("sim")
                             .section("initial_state");
    readInitialMotion(section, wp);
    ASSERT_TRUE(wp.initial_motion.enabled);
    World w(wp);
    const Truth t0 = w.truth();
    const auto& q0 = wp.initial_joint_positions_rad;
    const auto& qd0 = wp.initial_motion.joint_velocities_rad_s;
    for (std::size_t j = 0; j < q0.size(); ++j) {
        EXPECT_NEAR(t0.joint_pos_rad[j], q0[j], 1e-12);
        EXPECT_NEAR(t0.joint_vel_rad_s[j], qd0[j], 1e-12);
    }
    for (double h : t0.feet[0].corner_height_m)
        EXPECT_NEAR(h, -wp.initial_motion.sole_penetration_m, 1e-9);
    const auto model =
        stride::model::RobotModel::fromUrdfFile(adultConfig().urdf_path, adultConfig().joint_names);
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(q0.data(), 14);
    const Eigen::VectorXd qd = Eigen::Map<const Eigen::VectorXd>(qd0.data(), 14);
    const Eigen::VectorXd v =
        model.frameJacobian(q, model.linkIndex("trunk"), model.linkIndex("left_foot")) * qd;
    EXPECT_LT((t0.base_lin_vel_m_s - v.head<3>()).norm(),
              1e-6);  // foot frame = world (flat, yaw 0)
    EXPECT_LT((t0.base_ang_vel_world_rad_s - v.tail<3>()).norm(), 1e-6);
    // Held until a torque command: the state does not move.
    w.step(5);
    EXPECT_TRUE(w.initialMotionHeld());
    EXPECT_NEAR(w.truth().joint_vel_rad_s[0], qd0[0], 1e-12);
    EXPECT_LT((w.truth().base_pos_m - t0.base_pos_m).norm(), 1e-12);
}

// SolverParams::substeps: one World::step() of 1 ms in n Bullet steps is the same physics as n
// World::step()s of 1/n ms under the same (held) command: the servo efforts are re-evaluated and
// the contact forces read per Bullet step, nothing is applied twice or lost.
TEST(AdultWorld, SubstepsAreShorterBulletStepsUnderTheHeldCommand) {
    for (const int n : {2, 4}) {
        WorldParams split = adultParams(), fine = adultParams();
        split.solver.time_step_s = 1e-3;
        split.solver.substeps = n;
        fine.solver.time_step_s = 1e-3 / n;
        World a(split), b(fine);
        PdGravityStand ca, cb;
        for (int k = 0; k < 300; ++k) {  // 0.3 s: the robot settles on its eight corners
            a.setServoCommand(ca.commands(a));
            a.step();
            b.setServoCommand(cb.commands(b));
            b.step(n);
        }
        EXPECT_NEAR(a.time_s(), b.time_s(), 1e-12);
        const Truth ta = a.truth(), tb = b.truth();
        for (std::size_t j = 0; j < ta.joint_pos_rad.size(); ++j) {
            EXPECT_NEAR(ta.joint_pos_rad[j], tb.joint_pos_rad[j], 1e-12) << n << " " << j;
            EXPECT_NEAR(ta.joint_vel_rad_s[j], tb.joint_vel_rad_s[j], 1e-10) << n << " " << j;
        }
        for (int f = 0; f < 2; ++f) {
            EXPECT_GT(ta.feet[f].force_n.z(), 100.0) << n;  // standing: the contact forces read
            EXPECT_NEAR(ta.feet[f].force_n.z(), tb.feet[f].force_n.z(), 1e-6) << n << " " << f;
        }
    }
}

TEST(AdultWorld, SubstepsOutOfRangeAreRejected) {
    WorldParams p = adultParams();
    p.solver.substeps = 0;
    EXPECT_THROW(World{p}, SimError);
}
