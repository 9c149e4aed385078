#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stride/math/lqr.hpp"
#include "stride/math/state_space.hpp"

using namespace stride::math;

namespace {
bool allStable(const Eigen::VectorXcd& p) {
    for (Eigen::Index i = 0; i < p.size(); ++i)
        if (!(p(i).real() < 0.0)) return false;
    return true;
}
}  // namespace

TEST(Care, ScalarClosedForm) {
    // 2 a P - P^2 b^2 / r + q = 0  ->  P = r (a + sqrt(a^2 + b^2 q / r)) / b^2.
    for (double a : {-2.0, 0.0, 3.0}) {
        const double b = 1.5, q = 2.0, r = 0.5;
        const auto s =
            solveCare(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                      Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r));
        const double P = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
        EXPECT_NEAR(s.P(0, 0), P, 1e-12 * (1 + P)) << "a " << a;
        EXPECT_NEAR(s.K(0, 0), b * P / r, 1e-11);
        EXPECT_LT(s.residual, 1e-12);
    }
}

TEST(Care, DoubleIntegratorKnownSolution) {
    Eigen::Matrix2d A;
    A << 0, 1, 0, 0;
    const Eigen::Vector2d B(0, 1);
    const auto s = solveCare(A, B, Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Identity(1, 1));
    Eigen::Matrix2d P;
    P << std::sqrt(3.0), 1, 1, std::sqrt(3.0);
    EXPECT_TRUE(s.P.isApprox(P, 1e-12));
    EXPECT_NEAR(s.K(0, 0), 1.0, 1e-12);
    EXPECT_NEAR(s.K(0, 1), std::sqrt(3.0), 1e-12);
    EXPECT_TRUE(allStable(s.closed_loop_poles));
}

TEST(Care, RandomUnstableSystemsSatisfyTheEquation) {
    std::mt19937 rng(11);
    std::normal_distribution<double> n(0.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        const int nx = 2 + trial % 4, nu = 1 + trial % 2;
        Eigen::MatrixXd A(nx, nx), B(nx, nu), M(nx, nx);
        for (int i = 0; i < nx; ++i)
            for (int j = 0; j < nx; ++j) {
                A(i, j) = n(rng);
                M(i, j) = n(rng);
            }
        for (int i = 0; i < nx; ++i)
            for (int j = 0; j < nu; ++j) B(i, j) = n(rng);
        const Eigen::MatrixXd Q = M * M.transpose() + 0.1 * Eigen::MatrixXd::Identity(nx, nx);
        const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(nu, nu) * (0.5 + trial * 0.1);
        const auto s = solveCare(A, B, Q, R);
        const Eigen::MatrixXd res =
            A.transpose() * s.P + s.P * A - s.P * B * R.inverse() * B.transpose() * s.P + Q;
        EXPECT_LT(res.norm() / Q.norm(), 1e-10) << "trial " << trial;
        EXPECT_TRUE(allStable(s.closed_loop_poles)) << "trial " << trial;
        EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s.P).eigenvalues().minCoeff(),
                  -1e-9);
    }
}

TEST(Care, RejectsBadInput) {
    Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
    const Eigen::Vector2d B(1, 0);  // second unstable mode uncontrollable
    EXPECT_THROW(solveCare(A, B, Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Identity(1, 1)),
                 std::runtime_error);
    EXPECT_THROW(solveCare(A, B, Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Zero(1, 1)),
                 std::invalid_argument);
    EXPECT_THROW(solveCare(A, B, -Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Identity(1, 1)),
                 std::invalid_argument);
    EXPECT_THROW(solveCare(A, Eigen::Vector3d(1, 0, 0), Eigen::Matrix2d::Identity(),
                           Eigen::MatrixXd::Identity(1, 1)),
                 std::invalid_argument);
}

TEST(Lyapunov, SolvesStableCase) {
    Eigen::Matrix2d A;
    A << -1, 2, 0, -3;
    const Eigen::Matrix2d Q = Eigen::Matrix2d::Identity();
    const Eigen::MatrixXd X = solveContinuousLyapunov(A, Q);
    EXPECT_LT((A.transpose() * X + X * A + Q).norm(), 1e-12);
}

TEST(Bryson, DiagonalInverseSquares) {
    const Eigen::MatrixXd W = brysonWeights(Eigen::Vector2d(0.1, 2.0));
    EXPECT_DOUBLE_EQ(W(0, 0), 100.0);
    EXPECT_DOUBLE_EQ(W(1, 1), 0.25);
    EXPECT_DOUBLE_EQ(W(0, 1), 0.0);
    EXPECT_THROW(brysonWeights(Eigen::Vector2d(0.0, 1.0)), std::invalid_argument);
}

TEST(PaperModel, PolesMatchTheText) {
    // §VI: "one fast pole (236.3 rad/s) ... and one slower pole (16.77 rad/s)".
    const StateSpace m = paperSagittalModel();
    Eigen::VectorXcd p = poles(m);
    std::vector<double> re = {p(0).real(), p(1).real()};
    std::sort(re.begin(), re.end());
    EXPECT_NEAR(re[0], -236.3, 0.1);
    EXPECT_NEAR(re[1], -16.77, 0.01);
    EXPECT_NEAR(p(0).imag(), 0.0, 1e-9);
}

TEST(PaperModel, Eq22AndEq24InvertEachOther) {
    const StateSpace m = paperSagittalModel();
    for (PdGains pd :
         {PdGains{0.5, 0.02}, PdGains{2.0, 0.1}, PdGains{-1.0, 0.05}, PdGains{3.0, 0.0}}) {
        const Eigen::RowVectorXd K = pdToStateFeedback(m, pd);
        const PdGains back = stateFeedbackToPd(m, K);
        EXPECT_NEAR(back.kp, pd.kp, 1e-10 * (1 + std::abs(pd.kp)));
        EXPECT_NEAR(back.kd, pd.kd, 1e-10 * (1 + std::abs(pd.kd)));
    }
    // And the other way round, starting from an LQR gain.
    const Eigen::Matrix2d Q = brysonWeights(Eigen::Vector2d(0.05, 0.2));
    const auto s = solveCare(m.A, m.B, Q, brysonWeights(Eigen::VectorXd::Constant(1, 0.5)));
    const PdGains pd = stateFeedbackToPd(m, s.K);
    EXPECT_TRUE(pdToStateFeedback(m, pd).isApprox(s.K, 1e-10));
}

TEST(PaperModel, PdFeedbackEqualsStateFeedbackInSimulation) {
    // u = -Kp y - Kd y' with y' = CAx + CBu solved for u must give the same motion as u = -K x.
    const StateSpace m = paperSagittalModel();
    const PdGains pd{1.5, 0.03};
    const Eigen::RowVectorXd K = pdToStateFeedback(m, pd);
    Eigen::Vector2d x(0.01, -0.02);
    const double cb = (m.C * m.B)(0, 0);
    for (int k = 0; k < 100; ++k) {
        const double y = (m.C * x)(0, 0);
        const double ca_x = (m.C * m.A * x)(0, 0);
        const double u_pd = (-pd.kp * y - pd.kd * ca_x) / (1.0 + pd.kd * cb);
        const double u_sf = -(K * x)(0, 0);
        ASSERT_NEAR(u_pd, u_sf, 1e-12);
        const double ydot = ca_x + cb * u_pd;
        EXPECT_NEAR(u_pd, -pd.kp * y - pd.kd * ydot, 1e-12);
        x += 1e-4 * (m.A * x + m.B * u_sf);
    }
}

TEST(PaperModel, RejectsNonPdModels) {
    StateSpace m = paperSagittalModel();
    m.D(0, 0) = 0.1;
    EXPECT_THROW(pdToStateFeedback(m, {1.0, 0.1}), std::invalid_argument);
    StateSpace m2 = paperSagittalModel();
    // Kd with 1 + Kd CB = 0.
    const double cb = (m2.C * m2.B)(0, 0);
    EXPECT_THROW(pdToStateFeedback(m2, {1.0, -1.0 / cb}), std::domain_error);
}

TEST(StateSpaceConversions, ZohRoundTripAndDcGain) {
    const StateSpace c = paperSagittalModel();
    const StateSpace d = discretizeZoh(c, 0.005);
    EXPECT_NEAR(dcGain(d)(0, 0), dcGain(c)(0, 0), 1e-9);
    const StateSpace c2 = continuousFromZoh(d);
    EXPECT_TRUE(c2.A.isApprox(c.A, 1e-9));
    EXPECT_TRUE(c2.B.isApprox(c.B, 1e-9));
    // Transfer function is realisation independent.
    const SecondOrderTf tf = transferFunction2(c);
    const StateSpace oc = observableCanonical(tf);
    const SecondOrderTf tf2 = transferFunction2(oc);
    EXPECT_NEAR(tf2.a1, tf.a1, 1e-9);
    EXPECT_NEAR(tf2.a0, tf.a0, 1e-9);
    EXPECT_NEAR(tf2.b1, tf.b1, 1e-9);
    EXPECT_NEAR(tf2.b0, tf.b0, 1e-9);
    EXPECT_NEAR(dcGain(oc)(0, 0), dcGain(c)(0, 0), 1e-12);
    // Discrete simulation step response converges to the DC gain.
    const Eigen::MatrixXd y = simulateDiscrete(d, Eigen::MatrixXd::Ones(400, 1));
    EXPECT_NEAR(y(399, 0), dcGain(c)(0, 0), 1e-6);
}
