// Dense Goldfarb–Idnani QP: KKT conditions on random problems, brute-force enumeration,
// degenerate and infeasible cases, warm start, invalid input.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "stride/math/qp.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using stride::math::DenseQpSolver;
using stride::math::kQpInfinity;
using stride::math::QpActiveConstraint;
using stride::math::QpProblem;
using stride::math::QpResult;
using stride::math::QpStatus;

struct KktError {
    double stationarity = 0, primal = 0, dual = 0, complementarity = 0;
    double max() const { return std::max({stationarity, primal, dual, complementarity}); }
};

// Relative KKT residuals with the header's sign convention.
KktError kkt(const QpProblem& p, const QpResult& r) {
    KktError e;
    const VectorXd& x = r.x;
    const double xs = 1.0 + x.cwiseAbs().maxCoeff();
    VectorXd grad = p.H * x + p.g;
    VectorXd res = grad;
    if (p.A_eq.rows()) res += p.A_eq.transpose() * r.y_eq;
    if (p.A_in.rows()) res += p.A_in.transpose() * r.y_in;
    if (p.lb.size()) res += r.y_bound;
    double scale = 1.0 + p.g.cwiseAbs().maxCoeff() + (p.H * x).cwiseAbs().maxCoeff();
    e.stationarity = res.cwiseAbs().maxCoeff() / scale;
    const double ys = 1.0 + std::max({r.y_eq.size() ? r.y_eq.cwiseAbs().maxCoeff() : 0.0,
                                      r.y_in.size() ? r.y_in.cwiseAbs().maxCoeff() : 0.0,
                                      r.y_bound.size() ? r.y_bound.cwiseAbs().maxCoeff() : 0.0});
    for (int i = 0; i < p.A_eq.rows(); ++i) {
        const double rs = 1.0 + std::abs(p.b_eq[i]) + p.A_eq.row(i).norm() * xs;
        e.primal = std::max(e.primal, std::abs(p.A_eq.row(i).dot(x) - p.b_eq[i]) / rs);
    }
    const auto check = [&](double v, double lo, double hi, double y, double rs) {
        if (lo > -kQpInfinity) e.primal = std::max(e.primal, (lo - v) / rs);
        if (hi < kQpInfinity) e.primal = std::max(e.primal, (v - hi) / rs);
        // Dual feasibility: y > 0 needs an upper bound, y < 0 a lower bound.
        if (y > 0 && hi == kQpInfinity) e.dual = std::max(e.dual, y / ys);
        if (y < 0 && lo == -kQpInfinity) e.dual = std::max(e.dual, -y / ys);
        // Complementarity: y⁺ (hi − v) = 0, y⁻ (v − lo) = 0.
        if (y > 0 && hi < kQpInfinity)
            e.complementarity = std::max(e.complementarity, y * std::abs(hi - v) / (ys * rs));
        if (y < 0 && lo > -kQpInfinity)
            e.complementarity = std::max(e.complementarity, -y * std::abs(v - lo) / (ys * rs));
    };
    for (int i = 0; i < p.A_in.rows(); ++i) {
        const double rs = 1.0 +
                          std::max(std::isfinite(p.lb_in[i]) ? std::abs(p.lb_in[i]) : 0.0,
                                   std::isfinite(p.ub_in[i]) ? std::abs(p.ub_in[i]) : 0.0) +
                          p.A_in.row(i).norm() * xs;
        check(p.A_in.row(i).dot(x), p.lb_in[i], p.ub_in[i], r.y_in[i], rs);
    }
    for (int j = 0; j < p.lb.size(); ++j) {
        const double rs = 1.0 + std::abs(x[j]);
        check(x[j], p.lb[j], p.ub[j], r.y_bound[j], rs);
    }
    return e;
}

struct RandomQp {
    std::mt19937 rng;
    explicit RandomQp(unsigned seed) : rng(seed) {}
    double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
    int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }

    // Feasible by construction: every constraint holds at a random x0 (some tightly).
    QpProblem make(int n, int m_eq, int m_in, bool bounds) {
        QpProblem p;
        p.resize(n, m_eq, m_in);
        MatrixXd M = MatrixXd::NullaryExpr(n, n, [&]() { return uni(-1, 1); });
        p.H = M.transpose() * M + uni(0.01, 1.0) * MatrixXd::Identity(n, n);
        p.g = VectorXd::NullaryExpr(n, [&]() { return uni(-5, 5); });
        VectorXd x0 = VectorXd::NullaryExpr(n, [&]() { return uni(-1, 1); });
        p.A_eq = MatrixXd::NullaryExpr(m_eq, n, [&]() { return uni(-1, 1); });
        p.b_eq = p.A_eq * x0;
        p.A_in = MatrixXd::NullaryExpr(m_in, n, [&]() { return uni(-1, 1); });
        VectorXd v = p.A_in * x0;
        for (int i = 0; i < m_in; ++i) {
            const int kind = integer(0, 4);
            const double lo = v[i] - (integer(0, 3) == 0 ? 0.0 : uni(0, 1));
            const double hi = v[i] + (integer(0, 3) == 0 ? 0.0 : uni(0, 1));
            p.lb_in[i] = (kind == 1) ? -kQpInfinity : lo;
            p.ub_in[i] = (kind == 2) ? kQpInfinity : hi;
            if (kind == 3) p.lb_in[i] = p.ub_in[i] = v[i];  // equality written as a row
        }
        if (bounds) {
            for (int j = 0; j < n; ++j) {
                const int kind = integer(0, 3);
                p.lb[j] = (kind == 1) ? -kQpInfinity : x0[j] - uni(0, 0.5);
                p.ub[j] = (kind == 2) ? kQpInfinity : x0[j] + uni(0, 0.5);
            }
        } else {
            p.lb.resize(0);
            p.ub.resize(0);
        }
        return p;
    }
};

TEST(Qp, RandomProblemsSatisfyKkt) {
    RandomQp gen(12345);
    DenseQpSolver solver;
    QpResult r;
    int solved = 0;
    double worst = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        const int n = gen.integer(2, 20);
        const int m_eq = gen.integer(0, std::min(3, n - 1));
        const int m_in = gen.integer(0, 2 * n);
        QpProblem p = gen.make(n, m_eq, m_in, gen.integer(0, 1) == 1);
        ASSERT_EQ(solver.solve(p, r), QpStatus::kOptimal)
            << "trial " << trial << " n " << n << ": " << r.message;
        const KktError e = kkt(p, r);
        worst = std::max(worst, e.max());
        ASSERT_LT(e.stationarity, 1e-8) << "trial " << trial;
        ASSERT_LT(e.primal, 1e-8) << "trial " << trial;
        ASSERT_LT(e.dual, 1e-8) << "trial " << trial;
        ASSERT_LT(e.complementarity, 1e-8) << "trial " << trial;
        ++solved;
    }
    std::printf("[qp] %d random problems, worst relative KKT residual %.3g\n", solved, worst);
}

// Reference: enumerate every subset of single-sided constraints as equalities, keep the KKT
// point (primal and dual feasible); for a strictly convex QP it is the unique optimum.
bool bruteForce(const QpProblem& p, VectorXd& x_best) {
    const int n = p.numVariables();
    std::vector<VectorXd> normals;
    std::vector<double> rhs;
    for (int i = 0; i < p.numInequalities(); ++i) {
        if (p.lb_in[i] > -kQpInfinity) {
            normals.push_back(p.A_in.row(i).transpose());
            rhs.push_back(p.lb_in[i]);
        }
        if (p.ub_in[i] < kQpInfinity) {
            normals.push_back(-p.A_in.row(i).transpose());
            rhs.push_back(-p.ub_in[i]);
        }
    }
    for (int j = 0; j < p.lb.size(); ++j) {
        if (p.lb[j] > -kQpInfinity) {
            normals.push_back(VectorXd::Unit(n, j));
            rhs.push_back(p.lb[j]);
        }
        if (p.ub[j] < kQpInfinity) {
            normals.push_back(-VectorXd::Unit(n, j));
            rhs.push_back(-p.ub[j]);
        }
    }
    const int m = static_cast<int>(normals.size());
    const int me = p.numEqualities();
    bool found = false;
    double best = kQpInfinity;
    for (int mask = 0; mask < (1 << m); ++mask) {
        std::vector<int> set;
        for (int k = 0; k < m; ++k)
            if (mask & (1 << k)) set.push_back(k);
        const int q = me + static_cast<int>(set.size());
        if (q > n) continue;
        MatrixXd K = MatrixXd::Zero(n + q, n + q);
        VectorXd b = VectorXd::Zero(n + q);
        K.topLeftCorner(n, n) = p.H;
        b.head(n) = -p.g;
        MatrixXd N(n, q);
        for (int i = 0; i < me; ++i) N.col(i) = p.A_eq.row(i).transpose();
        for (int i = 0; i < static_cast<int>(set.size()); ++i) N.col(me + i) = normals[set[i]];
        for (int i = 0; i < me; ++i) b[n + i] = p.b_eq[i];
        for (int i = 0; i < static_cast<int>(set.size()); ++i) b[n + me + i] = rhs[set[i]];
        K.topRightCorner(n, q) = -N;
        K.bottomLeftCorner(q, n) = N.transpose();
        Eigen::FullPivLU<MatrixXd> lu(K);
        if (lu.rank() < n + q) continue;
        VectorXd sol = lu.solve(b);
        VectorXd x = sol.head(n);
        bool ok = true;
        for (int i = 0; i < static_cast<int>(set.size()); ++i)
            if (sol[n + me + i] < -1e-10) ok = false;
        for (int k = 0; k < m && ok; ++k)
            if (normals[k].dot(x) < rhs[k] - 1e-10) ok = false;
        if (!ok) continue;
        const double f = 0.5 * x.dot(p.H * x) + p.g.dot(x);
        if (f < best) {
            best = f;
            x_best = x;
            found = true;
        }
    }
    return found;
}

TEST(Qp, MatchesBruteForceEnumerationOnSmallProblems) {
    RandomQp gen(777);
    DenseQpSolver solver;
    QpResult r;
    int compared = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        const int n = gen.integer(1, 4);
        const int m_eq = gen.integer(0, std::min(1, n - 1));
        const int m_in = gen.integer(0, 3);
        QpProblem p = gen.make(n, m_eq, m_in, gen.integer(0, 2) == 0);
        // Keep at most 6 single-sided constraints: drop bounds if needed.
        int m = 0;
        for (int i = 0; i < m_in; ++i)
            m += (p.lb_in[i] > -kQpInfinity) + (p.ub_in[i] < kQpInfinity);
        for (int j = 0; j < p.lb.size(); ++j)
            m += (p.lb[j] > -kQpInfinity) + (p.ub[j] < kQpInfinity);
        if (m > 6) {
            p.lb.resize(0);
            p.ub.resize(0);
        }
        VectorXd x_ref;
        ASSERT_TRUE(bruteForce(p, x_ref)) << "trial " << trial;
        ASSERT_EQ(solver.solve(p, r), QpStatus::kOptimal) << "trial " << trial << r.message;
        EXPECT_LT((r.x - x_ref).cwiseAbs().maxCoeff(), 1e-8 * (1 + x_ref.cwiseAbs().maxCoeff()))
            << "trial " << trial;
        ++compared;
    }
    EXPECT_EQ(compared, 1500);
}

TEST(Qp, UnconstrainedAndSimpleBounds) {
    QpProblem p;
    p.resize(2, 0, 0);
    p.H << 2, 0, 0, 2;
    p.g << -2, -4;  // minimum at (1, 2)
    DenseQpSolver solver;
    QpResult r;
    ASSERT_EQ(solver.solve(p, r), QpStatus::kOptimal);
    EXPECT_NEAR(r.x[0], 1, 1e-12);
    EXPECT_NEAR(r.x[1], 2, 1e-12);
    EXPECT_EQ(r.iterations, 0);
    p.ub << 0.5, kQpInfinity;
    ASSERT_EQ(solver.solve(p, r), QpStatus::kOptimal);
    EXPECT_NEAR(r.x[0], 0.5, 1e-12);
    EXPECT_NEAR(r.x[1], 2, 1e-12);
    EXPECT_NEAR(r.y_bound[0], 1.0, 1e-12);  // H x + g + y = 0 → y = 2 − 2·0.5
    ASSERT_EQ(r.active_set.size(), 1u);
    EXPECT_EQ(r.active_set[0], (QpActiveConstraint{QpActiveConstraint::Kind::kBound, 0, true}));
}

TEST(Qp, DuplicateConstraints) {
    QpProblem p;
    p.resize(3, 0, 4);
    p.H = MatrixXd::Identity(3, 3);
    p.g << -1, -1, -1;
    // x0 + x1 ≤ 0 three times, and a scaled copy.
    p.A_in.row(0) << 1, 1, 0;
    p.A_in.row(1) << 1, 1, 0;
    p.A_in.row(2) << 1, 1, 0;
    p.A_in.row(3) << 2, 2, 0;
    p.ub_in << 0, 0, 0, 0;
    DenseQpSolver solver;
    QpResult r;
    ASSERT_EQ(solver.solve(p, r), QpStatus::kOptimal) << r.message;
    EXPECT_NEAR(r.x[0], 0, 1e-12);
    EXPECT_NEAR(r.x[1], 0, 1e-12);
    EXPECT_NEAR(r.x[2], 1, 1e-12);
    EXPECT_LT(kkt(p, r).max(), 1e-10);
}

TEST(Qp, LinearlyDependentEqualities) {
    QpProblem p;
    p.resize(3, 3, 0);
    p.H = MatrixXd::Identity(3, 3);
    p.g << 1, 2, 3;
    p.A_eq << 1, 0, 1, 0, 1, 1, 1, 1, 2;  // row 2 = row 0 + row 1
    p.b_eq << 1, 2, 3;
    DenseQpSolver solver;
    QpResult r;
    ASSERT_EQ(solver.solve(p, r), QpStatus::kOptimal) << r.message;
    EXPECT_LT(kkt(p, r).max(), 1e-10);
    // Inconsistent right-hand side: infeasible, reported, no crash.
    p.b_eq[2] = 4;
    EXPECT_EQ(solver.solve(p, r), QpStatus::kInfeasible);
    EXPECT_STRNE(r.message, "");
}

TEST(Qp, ActiveConstraintWithZeroMultiplier) {
    // Unconstrained optimum x* = (1, 1) lies exactly on x0 + x1 ≤ 2 and x0 ≤ 1.
    QpProblem p;
    p.resize(2, 0, 1);
    p.H = MatrixXd::Identity(2, 2);
    p.g << -1, -1;
    p.A_in.row(0) << 1, 1;
    p.ub_in << 2;
    p.ub << 1, kQpInfinity;
    DenseQpSolver solver;
    QpResult r;
    ASSERT_EQ(solver.solve(p, r), QpStatus::kOptimal);
    EXPECT_NEAR(r.x[0], 1, 1e-12);
    EXPECT_NEAR(r.x[1], 1, 1e-12);
    EXPECT_NEAR(r.y_in[0], 0, 1e-12);
    EXPECT_NEAR(r.y_bound[0], 0, 1e-12);
    // Degenerate vertex: three constraints through the optimum in 2-D, one redundant.
    p.resize(2, 0, 3);
    p.H = MatrixXd::Identity(2, 2);
    p.g << -3, -3;  // pulls to (3, 3)
    p.A_in << 1, 0, 0, 1, 1, 1;
    p.ub_in << 1, 1, 2;
    ASSERT_EQ(solver.solve(p, r), QpStatus::kOptimal);
    EXPECT_NEAR(r.x[0], 1, 1e-12);
    EXPECT_NEAR(r.x[1], 1, 1e-12);
    EXPECT_LT(kkt(p, r).max(), 1e-10);
}

TEST(Qp, RandomDegenerateProblems) {
    // Random problems with duplicated rows, dependent equalities and constraints through the
    // unconstrained optimum.
    RandomQp gen(99);
    DenseQpSolver solver;
    QpResult r;
    for (int trial = 0; trial < 1000; ++trial) {
        const int n = gen.integer(3, 12);
        QpProblem p = gen.make(n, gen.integer(1, 2), gen.integer(2, n), true);
        // Dependent equality: sum of the first ones.
        const int me = p.numEqualities();
        p.A_eq.conservativeResize(me + 1, n);
        p.b_eq.conservativeResize(me + 1);
        p.A_eq.row(me) = p.A_eq.topRows(me).colwise().sum();
        p.b_eq[me] = p.b_eq.head(me).sum();
        // Duplicate an inequality row (scaled).
        const int mi = p.numInequalities();
        p.A_in.conservativeResize(mi + 1, n);
        p.lb_in.conservativeResize(mi + 1);
        p.ub_in.conservativeResize(mi + 1);
        const double sc = gen.uni(0.5, 3.0);
        p.A_in.row(mi) = sc * p.A_in.row(0);
        p.lb_in[mi] = p.lb_in[0] * sc;
        p.ub_in[mi] = p.ub_in[0] * sc;
        ASSERT_EQ(solver.solve(p, r), QpStatus::kOptimal) << "trial " << trial << r.message;
        ASSERT_LT(kkt(p, r).max(), 1e-8) << "trial " << trial;
        // Constraint through the optimum with zero multiplier: add a row tight at x*.
        const VectorXd xs = r.x;
        p.A_in.conservativeResize(mi + 2, n);
        p.lb_in.conservativeResize(mi + 2);
        p.ub_in.conservativeResize(mi + 2);
        p.A_in.row(mi + 1) = VectorXd::NullaryExpr(n, [&]() { return gen.uni(-1, 1); });
        p.lb_in[mi + 1] = -kQpInfinity;
        p.ub_in[mi + 1] = p.A_in.row(mi + 1).dot(xs);
        ASSERT_EQ(solver.solve(p, r), QpStatus::kOptimal) << "trial " << trial << r.message;
        ASSERT_LT(kkt(p, r).max(), 1e-8) << "trial " << trial;
        EXPECT_LT((r.x - xs).cwiseAbs().maxCoeff(), 1e-7 * (1 + xs.cwiseAbs().maxCoeff()));
    }
}

TEST(Qp, InfeasibleProblemsAreDetected) {
    DenseQpSolver solver;
    QpResult r;
    QpProblem p;
    p.resize(2, 0, 0);
    p.H = MatrixXd::Identity(2, 2);
    // Contradictory variable bounds.
    p.lb << 1, 0;
    p.ub << 0, 1;
    EXPECT_EQ(solver.solve(p, r), QpStatus::kInfeasible);
    // Contradictory row bounds.
    p.resize(2, 0, 1);
    p.H = MatrixXd::Identity(2, 2);
    p.A_in << 1, 1;
    p.lb_in << 2;
    p.ub_in << 1;
    EXPECT_EQ(solver.solve(p, r), QpStatus::kInfeasible);
    // Two one-sided rows that cannot both hold: x0 + x1 ≥ 2, x0 + x1 ≤ 1.
    p.resize(2, 0, 2);
    p.H = MatrixXd::Identity(2, 2);
    p.A_in << 1, 1, 1, 1;
    p.lb_in << 2, -kQpInfinity;
    p.ub_in << kQpInfinity, 1;
    EXPECT_EQ(solver.solve(p, r), QpStatus::kInfeasible);
    // Row vs bounds: x0 + x1 ≥ 3 with x ≤ 1.
    p.resize(2, 0, 1);
    p.H = MatrixXd::Identity(2, 2);
    p.A_in << 1, 1;
    p.lb_in << 3;
    p.ub << 1, 1;
    EXPECT_EQ(solver.solve(p, r), QpStatus::kInfeasible);
    // Equality vs bound.
    p.resize(2, 1, 0);
    p.H = MatrixXd::Identity(2, 2);
    p.A_eq << 1, 0;
    p.b_eq << 2;
    p.ub << 1, kQpInfinity;
    EXPECT_EQ(solver.solve(p, r), QpStatus::kInfeasible);
    // Random: a feasible problem made infeasible by an opposite copy of a shifted row.
    RandomQp gen(4242);
    int detected = 0;
    for (int trial = 0; trial < 500; ++trial) {
        const int n = gen.integer(2, 15);
        QpProblem q = gen.make(n, gen.integer(0, 1), gen.integer(1, n), gen.integer(0, 1) == 1);
        const int mi = q.numInequalities();
        VectorXd a = VectorXd::NullaryExpr(n, [&]() { return gen.uni(-1, 1); });
        q.A_in.conservativeResize(mi + 2, n);
        q.lb_in.conservativeResize(mi + 2);
        q.ub_in.conservativeResize(mi + 2);
        q.A_in.row(mi) = a;
        q.A_in.row(mi + 1) = -a;
        q.lb_in[mi] = 1.0;  // aᵀx ≥ 1
        q.ub_in[mi] = kQpInfinity;
        q.lb_in[mi + 1] = 0.0;  // −aᵀx ≥ 0 → aᵀx ≤ 0
        q.ub_in[mi + 1] = kQpInfinity;
        detected += solver.solve(q, r) == QpStatus::kInfeasible;
    }
    EXPECT_EQ(detected, 500);
}

TEST(Qp, InvalidInputAndNonConvexity) {
    DenseQpSolver solver;
    QpResult r;
    QpProblem p;
    p.resize(2, 0, 0);
    p.H << 1, 0, 0, -1;  // indefinite
    EXPECT_EQ(solver.solve(p, r), QpStatus::kNotPositiveDefinite);
    p.H << 1, 1, 1, 1;  // singular PSD
    EXPECT_EQ(solver.solve(p, r), QpStatus::kNotPositiveDefinite);
    p.H << 1, 0, 0, 1;
    p.g << std::nan(""), 0;
    EXPECT_EQ(solver.solve(p, r), QpStatus::kInvalidInput);
    p.g << 0, 0;
    p.H(0, 1) = 0.5;  // asymmetric
    EXPECT_EQ(solver.solve(p, r), QpStatus::kInvalidInput);
    p.H(0, 1) = 0.0;
    p.g.resize(3);
    EXPECT_EQ(solver.solve(p, r), QpStatus::kInvalidInput);
    p.g.setZero(2);
    p.A_in.setOnes(1, 3);  // wrong columns
    p.lb_in.setZero(1);
    p.ub_in.setOnes(1);
    EXPECT_EQ(solver.solve(p, r), QpStatus::kInvalidInput);
    p.A_in.setOnes(1, 2);
    p.lb_in[0] = kQpInfinity;  // lower bound +inf is meaningless
    EXPECT_EQ(solver.solve(p, r), QpStatus::kInvalidInput);
    p.lb_in[0] = 0;
    EXPECT_EQ(solver.solve(p, r), QpStatus::kOptimal);
    QpProblem empty;
    EXPECT_EQ(solver.solve(empty, r), QpStatus::kInvalidInput);
    EXPECT_STREQ(stride::math::toString(QpStatus::kNotPositiveDefinite), "not_positive_definite");
}

TEST(Qp, MaxIterationsIsReported) {
    RandomQp gen(5);
    stride::math::QpSettings s;
    s.max_iterations = 1;
    DenseQpSolver solver(s);
    QpResult r;
    int hit = 0;
    for (int trial = 0; trial < 50; ++trial) {
        QpProblem p = gen.make(10, 0, 20, true);
        // Push the unconstrained optimum far out so many constraints become active.
        p.g *= 50;
        const QpStatus st = solver.solve(p, r);
        EXPECT_TRUE(st == QpStatus::kOptimal || st == QpStatus::kMaxIterations);
        hit += st == QpStatus::kMaxIterations;
    }
    EXPECT_GT(hit, 0);
}

TEST(Qp, WarmStartSameSolutionFewerIterations) {
    RandomQp gen(2024);
    DenseQpSolver solver;
    QpResult cold, warm;
    long cold_iter = 0, warm_iter = 0;
    for (int seq = 0; seq < 200; ++seq) {
        const int n = gen.integer(4, 15);
        QpProblem p = gen.make(n, gen.integer(0, 2), gen.integer(n, 2 * n), true);
        p.g *= 3;
        ASSERT_EQ(solver.solve(p, cold), QpStatus::kOptimal);
        stride::math::QpActiveSet prev = cold.active_set;
        // Same problem again: the warm start needs no iteration at all.
        ASSERT_EQ(solver.solve(p, prev, warm), QpStatus::kOptimal);
        EXPECT_LT((warm.x - cold.x).cwiseAbs().maxCoeff(), 1e-9 * (1 + cold.x.norm()));
        EXPECT_EQ(warm.iterations, 0);
        // A sequence of slowly changing problems, as in a control loop.
        for (int k = 0; k < 10; ++k) {
            p.g += VectorXd::NullaryExpr(n, [&]() { return gen.uni(-0.05, 0.05); });
            ASSERT_EQ(solver.solve(p, cold), QpStatus::kOptimal);
            ASSERT_EQ(solver.solve(p, prev, warm), QpStatus::kOptimal);
            EXPECT_LT((warm.x - cold.x).cwiseAbs().maxCoeff(), 1e-8 * (1 + cold.x.norm()));
            EXPECT_LT(kkt(p, warm).max(), 1e-8);
            cold_iter += cold.iterations;
            warm_iter += warm.iterations;
            prev = warm.active_set;
        }
    }
    std::printf("[qp] 2000 slowly varying problems: cold %ld iterations, warm %ld\n", cold_iter,
                warm_iter);
    EXPECT_LT(warm_iter * 3, cold_iter);
}

TEST(Qp, WarmStartWithWrongSetStillOptimal) {
    RandomQp gen(31);
    DenseQpSolver solver;
    QpResult cold, warm;
    for (int trial = 0; trial < 300; ++trial) {
        const int n = gen.integer(3, 10);
        QpProblem p = gen.make(n, gen.integer(0, 1), gen.integer(2, 2 * n), true);
        ASSERT_EQ(solver.solve(p, cold), QpStatus::kOptimal);
        stride::math::QpActiveSet junk;
        for (int i = 0; i < p.numInequalities(); ++i)
            junk.push_back({QpActiveConstraint::Kind::kInequality, i, gen.integer(0, 1) == 1});
        junk.push_back({QpActiveConstraint::Kind::kBound, 1000, false});  // ignored
        ASSERT_EQ(solver.solve(p, junk, warm), QpStatus::kOptimal) << warm.message;
        EXPECT_LT((warm.x - cold.x).cwiseAbs().maxCoeff(), 1e-8 * (1 + cold.x.norm()));
        EXPECT_LT(kkt(p, warm).max(), 1e-8);
    }
}

}  // namespace
