// JointCommandFilter: the start-up blend from the power-on pose (pose and compliances), the
// differentiated velocities and the low-passed accelerations of walking_control's JOINT_CMD.
#include <gtest/gtest.h>

#include <stdexcept>

#include "stride/gait/joint_command.hpp"

namespace sg = stride::gait;

namespace {

constexpr double kDt = 0.005;

Eigen::VectorXd ramp(double offset, double slope) {
    Eigen::VectorXd q(18);
    for (int i = 0; i < 18; ++i) q[i] = offset + slope * i;
    return q;
}

std::array<double, 18> filled(double v) {
    std::array<double, 18> a{};
    a.fill(v);
    return a;
}

sg::JointCommandInput input(double since_s, const Eigen::VectorXd& q, double compliance) {
    sg::JointCommandInput in;
    in.since_start_s = since_s;
    in.dt_s = kDt;
    in.pose = sg::JointPose::fromVector(q);
    in.compliance = filled(compliance);
    return in;
}

}  // namespace

TEST(JointCommand, BlendsThePowerOnPoseAndComplianceIntoTheGaitsOverTheStartUp) {
    sg::JointCommandParams params;
    params.startup_blend_s = 1.0;
    const Eigen::VectorXd start = ramp(0.1, 0.01), gait = ramp(-0.2, 0.02);
    sg::JointCommandFilter f(params, start, filled(0.9));
    auto out = f.step(input(0.0, gait, 0.3));
    EXPECT_LT((out.position_rad - start).norm(), 1e-12);  // at the start: the power-on pose
    EXPECT_LT(out.velocity_rad_s.norm(), 1e-9);           // at rest
    EXPECT_DOUBLE_EQ(out.compliance[5], 0.9);
    out = f.step(input(0.5, gait, 0.3));  // half-way, smoothstep(0.5) = 0.5
    EXPECT_LT((out.position_rad - 0.5 * (start + gait)).norm(), 1e-12);
    EXPECT_NEAR(out.compliance[5], 0.6, 1e-12);
    out = f.step(input(1.0, gait, 0.3));  // done: the gait's pose as given
    EXPECT_EQ(out.position_rad, gait);
    EXPECT_EQ(out.compliance, filled(0.3));
    EXPECT_GE(out.startup_blend, 1.0);
}

TEST(JointCommand, DifferentiatesThePoseAndLowPassesTheAcceleration) {
    sg::JointCommandParams params;
    params.startup_blend_s = 0.0;  // the gait's pose from the first cycle
    params.acceleration_filter_s = 0.02;
    const double c = 2.0;  // rad/s² on every joint: q = q0 + c t² / 2
    const Eigen::VectorXd q0 = ramp(0.1, 0.01);
    sg::JointCommandFilter f(params, q0, filled(0.5));
    const double a = kDt / (params.acceleration_filter_s + kDt);
    for (int k = 1; k <= 40; ++k) {
        const double t = k * kDt;
        const auto& out = f.step(input(t, (q0.array() + 0.5 * c * t * t).matrix(), 0.5));
        // Backward difference of the commanded position.
        const double v = 0.5 * c * (t * t - (t - kDt) * (t - kDt)) / kDt;
        EXPECT_NEAR(out.velocity_rad_s[7], v, 1e-9) << k;
        // The second difference is c from the second cycle on (the first: from rest); the
        // first-order filter approaches it as 1 - (1 - a)^n.
        if (k >= 2) {
            const double first = (0.5 * c * kDt) / kDt;  // cycle 1's raw value, from rest
            const double expected =
                c + (a * first - c) * std::pow(1.0 - a, k - 1);  // after cycle 1's a * first
            EXPECT_NEAR(out.acceleration_rad_s2[7], expected, 1e-6) << k;
        }
    }
    EXPECT_NEAR(f.output().acceleration_rad_s2[0], c, 0.01 * c);  // 0.2 s = 10 time constants
}

TEST(JointCommand, WithoutTheFilterTheAccelerationIsTheRawSecondDifference) {
    sg::JointCommandParams params;
    params.startup_blend_s = 0.0;
    params.acceleration_filter_s = 0.0;
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(18);
    sg::JointCommandFilter f(params, q0, filled(0.5));
    f.step(input(kDt, ramp(0.0, 0.0), 0.5));
    f.step(input(2 * kDt, ramp(0.001, 0.0), 0.5));  // a step of 1 mrad
    EXPECT_NEAR(f.output().acceleration_rad_s2[3], 0.001 / kDt / kDt, 1e-9);
}

TEST(JointCommand, RejectsAPoseOfTheWrongSize) {
    EXPECT_THROW(sg::JointCommandFilter({}, Eigen::VectorXd::Zero(12), filled(0.5)),
                 std::invalid_argument);
}
