// TorqueWalker (hzd/torque_walker.hpp): one tick of walking_control's `zmp` / `classical`
// controllers on the adult robot — stance tracking, the law, the drives' friction and the errors
// against h^d(θ) — composed as the process used to compose them.
#include <gtest/gtest.h>

#include <cmath>

#include "adult_fixture.hpp"
#include "stride/hzd/torque_walker.hpp"
#include "stride/robot/robot_yaml.hpp"

namespace stride::hzd {
namespace {

struct Drives {
    std::vector<DriveFriction> friction;
    Eigen::VectorXd limit;
};

// robot.yaml's drives (friction, torque limits) in the joint order.
Drives adultDrives() {
    const auto d = robot::loadRobotYaml(test::Adult::dir() + "robot.yaml");
    Drives out;
    out.limit.resize(static_cast<Eigen::Index>(d.drives.size()));
    for (std::size_t i = 0; i < d.drives.size(); ++i) {
        out.friction.push_back(d.drives[i].friction);
        out.limit[static_cast<Eigen::Index>(i)] = d.drives[i].max_torque_nm;
    }
    return out;
}

TorqueWalker walkerFor(TorqueLaw law, const TorqueWalkerParams& p) {
    const auto& a = test::adult();
    const Drives d = adultDrives();
    return TorqueWalker(a.model, a.ref, a.sole, d.friction, d.limit, law, p);
}

// The robot on its reference at phase s, left stance, the left foot down.
TorqueWalker::Input onReference(double s, TimeSample& ts) {
    test::adult().ref.atPhase(s, ts);
    TorqueWalker::Input in;
    in.q = ts.q;
    in.qd = ts.qd;
    in.t_s = s * test::adult().ref.duration();
    in.estimator_stance = common::Side::kLeft;
    in.contact_left = true;
    return in;
}

// On h^d the errors the paper plots are zero and the phase is the reference's; the torques are
// the law's plus exactly the friction compensation of the drives at the commanded q̈; the joint-PD
// reference is the state prediction_s ahead under that q̈; both laws, along the whole step.
TEST(TorqueWalker, OnTheReferenceTheErrorsVanishAndTheTorqueIsTheLawsPlusTheDrivesFriction) {
    const Drives drives = adultDrives();
    for (TorqueLaw law : {TorqueLaw::kZmp, TorqueLaw::kClassical}) {
        for (double s : {0.15, 0.3, 0.5, 0.7, 0.85}) {
            TorqueWalkerParams p;
            p.prediction_s = 0.004;
            TorqueWalkerParams no_friction = p;
            no_friction.friction.enabled = false;
            TorqueWalker walker = walkerFor(law, p);
            TorqueWalker bare = walkerFor(law, no_friction);
            TimeSample ts;
            const TorqueWalker::Input in = onReference(s, ts);
            const auto& out = walker.step(in);
            const auto& ref_out = bare.step(in);
            ASSERT_EQ(out.status, TorqueWalkerStatus::kOk) << s;
            EXPECT_EQ(out.stance.stance, common::Side::kLeft) << s;
            EXPECT_NEAR(out.phase, s, 1e-9) << s;
            EXPECT_NEAR(out.q2_error_rad, 0.0, 1e-9) << s;
            EXPECT_NEAR(out.theta_rate_error_rad_s, 0.0, 1e-9) << s;
            EXPECT_NEAR(out.q2_rate_error_rad_s, 0.0, 1e-9) << s;

            FrictionCompensation fc(drives.friction, p.friction);
            const Eigen::VectorXd expected = ref_out.tau + fc.step({&in.qd, &ref_out.qdd});
            EXPECT_EQ(out.qdd, ref_out.qdd) << s;
            EXPECT_LT((out.tau - expected).cwiseAbs().maxCoeff(), 1e-12) << s;
            EXPECT_GT((out.tau - ref_out.tau).cwiseAbs().maxCoeff(), 1e-3) << s;  // it is there
            EXPECT_DOUBLE_EQ(out.max_torque_ratio,
                             (out.tau.cwiseAbs().array() / drives.limit.array()).maxCoeff());
            const double h = p.prediction_s;
            EXPECT_LT((out.position_ref_rad - (in.q + in.qd * h + 0.5 * h * h * out.qdd))
                          .cwiseAbs()
                          .maxCoeff(),
                      1e-15);
            EXPECT_LT((out.velocity_ref_rad_s - (in.qd + out.qdd * h)).cwiseAbs().maxCoeff(),
                      1e-15);
            // The ZMP law puts the ZMP at ZMP^d (eq. 10); the classical law reports ZMP^d(θ).
            const Eigen::Vector2d zmp_d = test::adult().ref.zmpAt(out.stance.theta);
            EXPECT_LT((out.zmp_desired_m - zmp_d).norm(), 1e-12) << s;
            if (law == TorqueLaw::kZmp) {
                EXPECT_LT((out.zmp_m - out.zmp_desired_m).norm(), 1e-9) << s;
                EXPECT_GT(out.rcond, 0.0);
            } else {
                EXPECT_EQ(out.rcond, 0.0);
            }
        }
    }
}

// A law that gives no torques is reported as such (the process then sends no JOINT_CMD).
TEST(TorqueWalker, ASingularZmpLawIsReportedAndLeavesTheReferenceUntouched) {
    TorqueWalkerParams p;
    p.zmp.min_rcond = 2.0;  // above any reciprocal condition number: every A counts as singular
    TorqueWalker walker = walkerFor(TorqueLaw::kZmp, p);
    for (double s : {0.2, 0.5, 0.8}) {
        TimeSample ts;
        const auto& out = walker.step(onReference(s, ts));
        EXPECT_EQ(out.status, TorqueWalkerStatus::kSingular) << s;
        EXPECT_EQ(out.position_ref_rad.size(), 0) << s;  // never an OK tick: never written
        EXPECT_NEAR(out.q2_error_rad, 0.0, 1e-9) << s;   // the errors are still reported
    }
}

}  // namespace
}  // namespace stride::hzd
