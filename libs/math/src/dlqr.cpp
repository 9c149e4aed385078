#include "stride/math/dlqr.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::math {

namespace {

std::string dims(const Eigen::MatrixXd& m) {
    return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

void checkSymmetric(const Eigen::MatrixXd& M, const char* name) {
    if ((M - M.transpose()).norm() > 1e-10 * (1.0 + M.norm()))
        throw std::invalid_argument(std::string("solveDare: ") + name + " is not symmetric");
}

}  // namespace

Eigen::MatrixXd dlqrGain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& R, const Eigen::MatrixXd& P) {
    const Eigen::MatrixXd S = R + B.transpose() * P * B;
    return S.ldlt().solve(B.transpose() * P * A);
}

Eigen::MatrixXd riccatiStep(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                            const Eigen::MatrixXd& P) {
    const Eigen::MatrixXd K = dlqrGain(A, B, R, P);
    const Eigen::MatrixXd Pn = A.transpose() * P * A - A.transpose() * P * B * K + Q;
    return 0.5 * (Pn + Pn.transpose());
}

DareSolution solveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R) {
    const auto n = A.rows(), m = B.cols();
    if (n == 0 || m == 0 || A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n ||
        R.rows() != m || R.cols() != m) {
        throw std::invalid_argument("solveDare: inconsistent sizes A " + dims(A) + ", B " +
                                    dims(B) + ", Q " + dims(Q) + ", R " + dims(R) +
                                    "; need A n x n, B n x m, Q n x n, R m x m");
    }
    if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite())
        throw std::invalid_argument("solveDare: A, B, Q or R contains NaN or Inf");
    checkSymmetric(Q, "Q");
    checkSymmetric(R, "R");
    const Eigen::MatrixXd Qs = 0.5 * (Q + Q.transpose());
    const Eigen::MatrixXd Rs = 0.5 * (R + R.transpose());
    Eigen::LLT<Eigen::MatrixXd> rllt(Rs);
    if (rllt.info() != Eigen::Success)
        throw std::invalid_argument("solveDare: R must be positive definite");
    if (Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Qs).eigenvalues().minCoeff() <
        -1e-12 * (1.0 + Qs.norm()))
        throw std::invalid_argument("solveDare: Q must be positive semi-definite");

    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd Ak = A, Gk = B * rllt.solve(B.transpose()), Hk = Qs;
    DareSolution sol;
    bool converged = false;
    for (int it = 0; it < 60; ++it) {
        const Eigen::PartialPivLU<Eigen::MatrixXd> lu(I + Gk * Hk);
        const Eigen::MatrixXd WA = lu.solve(Ak);  // (I + G H)⁻¹ A
        const Eigen::MatrixXd WG = lu.solve(Gk);  // (I + G H)⁻¹ G
        const Eigen::MatrixXd Hn = Hk + Ak.transpose() * Hk * WA;
        Gk = Gk + Ak * WG * Ak.transpose();
        Ak = Ak * WA;
        const double change = (Hn - Hk).norm();
        Hk = 0.5 * (Hn + Hn.transpose());
        sol.doubling_iterations = it + 1;
        if (!Hk.allFinite()) break;
        if (change <= 1e-14 * (1.0 + Hk.norm())) {
            converged = true;
            break;
        }
    }
    if (!converged) {
        throw std::runtime_error(
            "solveDare: doubling iteration did not converge: (A, B) not stabilisable or (A, Q) "
            "has an unobservable mode on the unit circle");
    }
    sol.P = Hk;
    sol.K = dlqrGain(A, B, Rs, sol.P);
    sol.closed_loop_poles = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * sol.K, false).eigenvalues();
    for (Eigen::Index i = 0; i < sol.closed_loop_poles.size(); ++i) {
        if (!(std::abs(sol.closed_loop_poles(i)) < 1.0)) {
            throw std::runtime_error(
                "solveDare: the solution does not stabilise A − B K (pole of magnitude " +
                std::to_string(std::abs(sol.closed_loop_poles(i))) + ")");
        }
    }
    const Eigen::MatrixXd res = riccatiStep(A, B, Qs, Rs, sol.P) - sol.P;
    sol.residual = res.norm() / std::max({Qs.norm(), sol.P.norm(), 1e-300});
    return sol;
}

}  // namespace stride::math
