// FrictionCompensation (hzd/friction_compensation.hpp): the servo model's friction (eq. 2 of the
// fused-angle paper) in the direction of the commanded motion, so a joint at rest is broken free.
#include <gtest/gtest.h>

#include <cmath>

#include "stride/hzd/friction_compensation.hpp"

namespace stride::hzd {
namespace {

// robot.yaml's ankle_roll drive (viscous 0.1 N m s/rad, Coulomb 0.1 N m, static 0.15 N m).
DriveFriction ankleRoll() {
    DriveFriction f;
    f.viscous_nm_s_rad = 0.1;
    f.coulomb_nm = 0.1;
    f.static_nm = 0.15;
    f.stribeck_rad_s = 0.1;
    return f;
}

double compensate(const FrictionCompensationParams& p, double qd, double qdd) {
    FrictionCompensation fc({ankleRoll()}, p);
    const Eigen::VectorXd v = Eigen::VectorXd::Constant(1, qd);
    const Eigen::VectorXd a = Eigen::VectorXd::Constant(1, qdd);
    return fc.step({&v, &a})[0];
}

// The Bullet defect (libs/hzd/README.md): the swing ankle at rest, the law asking for −48 rad/s²
// (0.16 N m on the foot, against 0.15 N m of static friction). With the measured rate alone the
// compensation is 0 and the joint stays stuck; with the commanded direction it is the full static
// friction, against the motion the law asks for, at every acceleration of a sweep in both signs.
TEST(FrictionCompensation, AJointAtRestGetsTheBreakawayTorqueInTheCommandedDirection) {
    FrictionCompensationParams p;
    FrictionCompensationParams measured_only = p;
    measured_only.lookahead_s = 0.0;
    for (double qdd : {-200.0, -48.0, -20.0, 20.0, 48.0, 200.0}) {
        EXPECT_EQ(compensate(measured_only, 0.0, qdd), 0.0) << qdd;
        const double tau = compensate(p, 0.0, qdd);
        EXPECT_GT(tau * qdd, 0.0) << qdd;  // pushes the way the law accelerates
        // |q̈| lookahead ≥ 0.06 rad/s = 3 sign rates: within 0.5 % of the full static friction.
        EXPECT_NEAR(std::abs(tau), 0.15, 0.15 * 5e-3) << qdd;
    }
    // No commanded motion, at rest: nothing (no chatter about rest).
    EXPECT_EQ(compensate(p, 0.0, 0.0), 0.0);
}

// A moving joint: the servo model's magnitude at the measured rate, in the direction of the
// motion the law asks for when the torque acts (q̇ + q̈ lookahead); a deceleration that does not
// reverse the joint within the lookahead keeps the sign of the rate.
TEST(FrictionCompensation, AMovingJointGetsTheServoModelsFrictionAtItsRate) {
    FrictionCompensationParams p;
    const DriveFriction f = ankleRoll();
    for (double qd : {-3.0, -0.5, -0.1, 0.1, 0.5, 3.0}) {
        const double beta = std::exp(-std::abs(qd) / f.stribeck_rad_s);
        const double magnitude =
            f.viscous_nm_s_rad * std::abs(qd) + f.coulomb_nm * (1.0 - beta) + f.static_nm * beta;
        const double qdd = -10.0 * qd;  // decelerating: q̇ + q̈ 0.003 = 0.97 q̇
        const double tau = compensate(p, qd, qdd);
        EXPECT_GT(tau * qd, 0.0) << qd;
        EXPECT_NEAR(std::abs(tau), magnitude * std::tanh(0.97 * std::abs(qd) / p.sign_rate_rad_s),
                    1e-12)
            << qd;
    }
    // Reversing within the lookahead: the compensation already pushes the new way.
    EXPECT_LT(compensate(p, 0.05, -100.0), 0.0);
}

TEST(FrictionCompensation, DisabledIsZeroAndSizesAreChecked) {
    FrictionCompensationParams off;
    off.enabled = false;
    EXPECT_EQ(compensate(off, 1.0, 10.0), 0.0);
    FrictionCompensation fc({ankleRoll(), ankleRoll()}, FrictionCompensationParams{});
    const Eigen::VectorXd v = Eigen::VectorXd::Zero(3), a = Eigen::VectorXd::Zero(3);
    EXPECT_THROW(fc.step({&v, &a}), std::invalid_argument);
}

}  // namespace
}  // namespace stride::hzd
