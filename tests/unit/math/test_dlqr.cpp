// Discrete LQR (steering paper eq. 46–47): the doubling solution against the closed form of the
// scalar DARE, against the plain Riccati difference iteration (brute force), and against the cost
// of a simulated closed loop.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stride/math/dlqr.hpp"

using namespace stride::math;

namespace {
Eigen::MatrixXd scalar(double v) {
    return Eigen::MatrixXd::Constant(1, 1, v);
}
}  // namespace

TEST(Dare, ScalarClosedForm) {
    // b² p² + (r(1 − a²) − q b²) p − q r = 0 (the DARE times r + b² p), positive root.
    for (double a : {-1.5, 0.3, 1.0, 2.0}) {
        const double b = 0.7, q = 2.0, r = 5.0;
        const auto s = solveDare(scalar(a), scalar(b), scalar(q), scalar(r));
        const double c = r * (1.0 - a * a) - q * b * b;
        const double p = (-c + std::sqrt(c * c + 4.0 * b * b * q * r)) / (2.0 * b * b);
        EXPECT_NEAR(s.P(0, 0), p, 1e-11 * (1.0 + p)) << "a " << a;
        EXPECT_NEAR(s.K(0, 0), a * b * p / (r + b * b * p), 1e-11);
        EXPECT_LT(std::abs(s.closed_loop_poles(0)), 1.0);
        EXPECT_LT(s.residual, 1e-12);
    }
}

TEST(Dare, MatchesTheRiccatiDifferenceIterationAndTheClosedLoopCost) {
    // A 4-state plant with an integrator (eigenvalue 1, the shape of A^e of eq. 42) and an
    // unstable mode, 3 inputs, Q = I, R = r I with r = 5 as in §7.2.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::MatrixXd A(4, 4), B(4, 3);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) A(i, j) = 0.4 * u(rng);
    A.row(3) << 0.3, -0.2, 0.1, 1.0;
    A.col(3).head(3).setZero();
    A(0, 0) = 1.3;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) B(i, j) = u(rng);
    const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(4, 4);
    const Eigen::MatrixXd R = 5.0 * Eigen::MatrixXd::Identity(3, 3);
    const auto s = solveDare(A, B, Q, R);
    EXPECT_LT(s.residual, 1e-12);
    // Brute force: the finite-horizon recursion from P = Q run until it stops changing.
    Eigen::MatrixXd P = Q;
    for (int k = 0; k < 20000; ++k) P = riccatiStep(A, B, Q, R, P);
    EXPECT_LT((P - s.P).norm(), 1e-9 * s.P.norm());
    EXPECT_LT((dlqrGain(A, B, R, P) - s.K).norm(), 1e-9);
    for (Eigen::Index i = 0; i < s.closed_loop_poles.size(); ++i)
        EXPECT_LT(std::abs(s.closed_loop_poles(i)), 1.0);
    // The cost of the closed loop from x0 is x0ᵀ P x0, and any other gain costs more.
    const Eigen::Vector4d x0(0.3, -0.1, 0.2, 0.5);
    const auto cost = [&](const Eigen::MatrixXd& K) {
        Eigen::VectorXd x = x0;
        double J = 0.0;
        for (int k = 0; k < 5000; ++k) {
            const Eigen::VectorXd v = -K * x;
            J += x.dot(Q * x) + v.dot(R * v);
            x = A * x + B * v;
        }
        return J;
    };
    EXPECT_NEAR(cost(s.K), x0.dot(s.P * x0), 1e-9 * x0.dot(s.P * x0));
    for (int t = 0; t < 5; ++t) {
        Eigen::MatrixXd dK(3, 4);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 4; ++j) dK(i, j) = 0.02 * u(rng);
        EXPECT_GT(cost(s.K + dK), cost(s.K));
    }
}

TEST(Dare, RejectsBadInputAndUnstabilisablePlants) {
    EXPECT_THROW(solveDare(Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Ones(3, 1),
                           Eigen::MatrixXd::Identity(2, 2), scalar(1)),
                 std::invalid_argument);
    EXPECT_THROW(solveDare(scalar(0.5), scalar(1), scalar(-1), scalar(1)), std::invalid_argument);
    EXPECT_THROW(solveDare(scalar(0.5), scalar(1), scalar(1), scalar(0)), std::invalid_argument);
    // An unstable mode the input cannot reach.
    Eigen::Matrix2d A;
    A << 1.5, 0, 0, 0.5;
    EXPECT_THROW(solveDare(A, Eigen::Vector2d(0, 1), Eigen::Matrix2d::Identity(), scalar(1)),
                 std::runtime_error);
}
