// Partial joint angles controller, eq. (18)–(22) and (29), steering paper.
#include <gtest/gtest.h>

#include "stride/hzd/partial_joint.hpp"
#include "test_helpers.hpp"

namespace stride::hzd {
namespace {

using test::fixtureRoles;
using test::randomVector;

TEST(PartialJoint, OutputsAreQPlusM1TimesQ2) {
    const StanceRoles& r = fixtureRoles().roles(stride::common::Side::kRight);
    PartialJointParams p;
    p.m1 = {0.5, 0, 0, 0, 0, 5, 0, 0, 0, -1};
    const PartialJointController c(p);
    const Eigen::MatrixXd C = c.outputMatrix(r, 14);
    std::mt19937 rng(4);
    const Eigen::VectorXd q = randomVector(rng, 14, 1.0);
    for (int k = 0; k < 10; ++k) {
        EXPECT_DOUBLE_EQ(C.row(k).dot(q),
                         q[r.Q[static_cast<size_t>(k)]] + p.m1[static_cast<size_t>(k)] * q[r.q2]);
    }
}

// W_j q̈ + H_j = ÿ + K_d/ε ẏ + K_p/ε² y for y = u − u^d(θ) − u_c(θ) along a motion (eq. 29),
// the time derivatives of y by differences.
TEST(PartialJoint, AccelerationConstraintIsEquation29) {
    const StanceRoles& r = fixtureRoles().roles(stride::common::Side::kLeft);
    const Eigen::MatrixXd& E = fixtureRoles().legExchange();
    const ReferenceGait ref = test::syntheticReference();
    const PartialJointParams p;
    const PartialJointController c(p);
    std::mt19937 rng(5);
    ReferenceSample s0;
    ref.atTheta(0.0, stride::common::Side::kLeft, E, s0);
    const Eigen::VectorXd q0 = s0.h + randomVector(rng, 14, 0.05);
    const Eigen::VectorXd qd0 = randomVector(rng, 14, 1.0), qdd = randomVector(rng, 14, 4.0);
    StepStartPolynomial mod(10);
    mod.reset(randomVector(rng, 10, 0.02), randomVector(rng, 10, 0.2), -0.1, 0.6, 0.05);
    const Eigen::MatrixXd C = c.outputMatrix(r, 14);
    auto y = [&](double t) {
        const Eigen::VectorXd q = q0 + qd0 * t + 0.5 * qdd * t * t;
        ReferenceSample s;
        ref.atTheta(r.theta_coeff.dot(q), stride::common::Side::kLeft, E, s);
        Eigen::VectorXd v, d1, d2;
        mod.evaluate(r.theta_coeff.dot(q), v, d1, d2);
        return Eigen::VectorXd(C * (q - s.h) - v);
    };
    ReferenceSample s;
    const double th = r.theta_coeff.dot(q0);
    ref.atTheta(th, stride::common::Side::kLeft, E, s);
    PartialJointController::Input in;
    in.q = &q0;
    in.qd = &qd0;
    in.h = &s.h;
    in.dh = &s.dh;
    in.ddh = &s.ddh;
    in.theta = th;
    in.theta_rate = r.theta_coeff.dot(qd0);
    in.roles = &r;
    in.modification = &mod;
    PartialJointController::Output out;
    c.step(in, out);
    const double h1 = 1e-6, h = 1e-4;
    const Eigen::VectorXd yd = (y(h1) - y(-h1)) / (2 * h1);
    const Eigen::VectorXd ydd = (y(h) - 2 * y(0) + y(-h)) / (h * h);
    EXPECT_NEAR((out.y - y(0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((out.y_rate - yd).norm(), 0.0, 1e-6);
    const double kd = p.kd / p.epsilon_s, kp = p.kp / (p.epsilon_s * p.epsilon_s);
    const Eigen::VectorXd lhs = ydd + kd * yd + kp * y(0);
    EXPECT_NEAR((out.Wj * qdd + out.Hj - lhs).norm(), 0.0, 1e-3 * (1.0 + lhs.norm()));
}

}  // namespace
}  // namespace stride::hzd
