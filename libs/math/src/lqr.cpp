#include "stride/math/lqr.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::math {

namespace {

std::string dims(const Eigen::MatrixXd& m) {
    return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

bool isStable(const Eigen::MatrixXd& A) {
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
    for (Eigen::Index i = 0; i < ev.size(); ++i)
        if (!(ev(i).real() < 0.0)) return false;
    return true;
}

double careResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G, const Eigen::MatrixXd& Q,
                    const Eigen::MatrixXd& P) {
    const Eigen::MatrixXd res = A.transpose() * P + P * A - P * G * P + Q;
    const double qn = Q.norm();
    return res.norm() / (qn > 0.0 ? qn : 1.0);
}

void checkSiso(const StateSpace& m, const char* where, bool need_two_states) {
    m.validate();
    if (m.isDiscrete() || m.inputs() != 1 || m.outputs() != 1 ||
        (need_two_states && m.states() != 2)) {
        throw std::invalid_argument(std::string(where) + ": needs a continuous SISO model" +
                                    (need_two_states ? " with 2 states" : "") + ", got " +
                                    std::to_string(m.states()) + " states, " +
                                    std::to_string(m.inputs()) + " inputs, " +
                                    std::to_string(m.outputs()) + " outputs");
    }
    if (m.D(0, 0) != 0.0) {
        throw std::invalid_argument(std::string(where) +
                                    ": needs D = 0 (PD feedback of y' is undefined with direct "
                                    "feedthrough); refit the model without a feedthrough term");
    }
}

}  // namespace

Eigen::MatrixXd solveContinuousLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
    const auto n = A.rows();
    if (A.cols() != n || Q.rows() != n || Q.cols() != n) {
        throw std::invalid_argument("solveContinuousLyapunov: A " + dims(A) + " and Q " + dims(Q) +
                                    " must be square of the same size");
    }
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd L(n * n, n * n);
    // vec(A^T X) = (I kron A^T) vec X, vec(X A) = (A^T kron I) vec X (column-major vec).
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
            L.block(i * n, j * n, n, n) = I(i, j) * A.transpose() + A(j, i) * I;
    Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(Eigen::MatrixXd(Q).data(), n * n);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(L);
    if (!lu.isInvertible()) {
        throw std::runtime_error(
            "solveContinuousLyapunov: A has eigenvalues with a_i + a_j = 0, no unique solution");
    }
    const Eigen::VectorXd x = lu.solve(-q);
    Eigen::MatrixXd X = Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
    return 0.5 * (X + X.transpose());
}

CareSolution solveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R) {
    const auto n = A.rows(), m = B.cols();
    if (n == 0 || A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n ||
        R.rows() != m || R.cols() != m || m == 0) {
        throw std::invalid_argument("solveCare: inconsistent sizes A " + dims(A) + ", B " +
                                    dims(B) + ", Q " + dims(Q) + ", R " + dims(R) +
                                    "; need A n x n, B n x m, Q n x n, R m x m");
    }
    if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite())
        throw std::invalid_argument("solveCare: A, B, Q or R contains NaN or Inf");
    const double symtol = 1e-10;
    if ((Q - Q.transpose()).norm() > symtol * (1.0 + Q.norm()))
        throw std::invalid_argument("solveCare: Q is not symmetric");
    if ((R - R.transpose()).norm() > symtol * (1.0 + R.norm()))
        throw std::invalid_argument("solveCare: R is not symmetric");
    const Eigen::MatrixXd Qs = 0.5 * (Q + Q.transpose());
    const Eigen::MatrixXd Rs = 0.5 * (R + R.transpose());
    Eigen::LLT<Eigen::MatrixXd> rllt(Rs);
    if (rllt.info() != Eigen::Success)
        throw std::invalid_argument("solveCare: R must be positive definite");
    const Eigen::VectorXd qev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Qs).eigenvalues();
    if (qev.minCoeff() < -1e-12 * (1.0 + Qs.norm()))
        throw std::invalid_argument("solveCare: Q must be positive semi-definite");

    const Eigen::MatrixXd RinvBt = rllt.solve(B.transpose());
    const Eigen::MatrixXd G = B * RinvBt;  // B R^-1 B^T

    // Hamiltonian and its matrix sign function; the stable invariant subspace [I; P] is the null
    // space of sign(H) + I.
    const auto N = 2 * n;
    Eigen::MatrixXd Z(N, N);
    Z << A, -G, -Qs, -A.transpose();
    CareSolution sol;
    bool converged = false;
    for (int it = 0; it < 100; ++it) {
        Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
        const double det = std::abs(lu.determinant());
        const Eigen::MatrixXd Zinv = lu.inverse();
        if (!(det > 0.0) || !std::isfinite(det) || !Zinv.allFinite()) {
            throw std::runtime_error(
                "solveCare: Hamiltonian is singular (eigenvalue on the imaginary axis): (A, B) not "
                "stabilisable or (A, Q) has an unobservable mode on the imaginary axis");
        }
        // Determinant scaling speeds up the early iterations; off once nearly converged.
        double c = std::pow(det, -1.0 / static_cast<double>(N));
        if (!std::isfinite(c) || c <= 0.0) c = 1.0;
        Eigen::MatrixXd Zn = 0.5 * (c * Z + Zinv / c);
        const double change = (Zn - Z).lpNorm<1>();
        Z = Zn;
        sol.sign_iterations = it + 1;
        if (change <= 1e-13 * Z.lpNorm<1>()) {
            converged = true;
            break;
        }
        if (change <= 1e-4 * Z.lpNorm<1>()) {
            // Unscaled Newton steps converge quadratically from here.
            Zn = 0.5 * (Z + Z.inverse());
            const double ch2 = (Zn - Z).lpNorm<1>();
            Z = Zn;
            if (ch2 <= 1e-13 * Z.lpNorm<1>()) {
                converged = true;
                break;
            }
        }
    }
    if (!converged) {
        throw std::runtime_error(
            "solveCare: matrix sign iteration did not converge: Hamiltonian eigenvalues near the "
            "imaginary axis; check that (A, B) is stabilisable and (A, Q) detectable");
    }
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd lhs(N, n), rhs(N, n);
    lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + I;
    rhs << Z.topLeftCorner(n, n) + I, Z.bottomLeftCorner(n, n);
    Eigen::MatrixXd P = lhs.colPivHouseholderQr().solve(-rhs);
    P = 0.5 * (P + P.transpose());
    Eigen::MatrixXd K = RinvBt * P;
    if (!P.allFinite() || !isStable(A - B * K)) {
        throw std::runtime_error(
            "solveCare: no stabilising solution found; (A, B) is probably not stabilisable");
    }

    // Newton-Kleinman refinement: each step solves a Lyapunov equation for the current gain.
    for (int it = 0; it < 20; ++it) {
        const Eigen::MatrixXd Ac = A - B * K;
        const Eigen::MatrixXd Pn = solveContinuousLyapunov(Ac, Qs + K.transpose() * Rs * K);
        const double change = (Pn - P).norm();
        P = Pn;
        K = RinvBt * P;
        sol.newton_iterations = it + 1;
        if (change <= 1e-14 * (1.0 + P.norm())) break;
    }
    sol.P = P;
    sol.K = K;
    sol.closed_loop_poles = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * K, false).eigenvalues();
    sol.residual = careResidual(A, G, Qs, P);
    return sol;
}

Eigen::MatrixXd brysonWeights(const Eigen::VectorXd& max_values) {
    Eigen::MatrixXd W = Eigen::MatrixXd::Zero(max_values.size(), max_values.size());
    for (Eigen::Index i = 0; i < max_values.size(); ++i) {
        const double v = max_values(i);
        if (!(v > 0.0) || !std::isfinite(v)) {
            throw std::invalid_argument("brysonWeights: maximum " + std::to_string(i) + " is " +
                                        std::to_string(v) + ", must be finite and > 0");
        }
        W(i, i) = 1.0 / (v * v);
    }
    return W;
}

Eigen::RowVectorXd pdToStateFeedback(const StateSpace& model, const PdGains& pd) {
    checkSiso(model, "pdToStateFeedback", false);
    const double cb = (model.C * model.B)(0, 0);
    const double den = 1.0 + pd.kd * cb;
    if (std::abs(den) < 1e-12) {
        throw std::domain_error("pdToStateFeedback: 1 + Kd C B = 0 for Kd = " +
                                std::to_string(pd.kd) + ", the PD law has no solution for u");
    }
    return (pd.kp * model.C + pd.kd * model.C * model.A) / den;  // eq. (22)
}

PdGains stateFeedbackToPd(const StateSpace& model, const Eigen::RowVectorXd& K) {
    checkSiso(model, "stateFeedbackToPd", true);
    if (K.size() != 2) throw std::invalid_argument("stateFeedbackToPd: K must be 1x2");
    Eigen::Matrix2d M;
    M.row(0) = model.C;
    M.row(1) = model.C * model.A - (model.C * model.B) * K;
    Eigen::FullPivLU<Eigen::Matrix2d> lu(M);
    if (!lu.isInvertible()) {
        throw std::domain_error(
            "stateFeedbackToPd: [C; CA - CBK] is singular, K cannot be realised by PD feedback "
            "of y = Cx");
    }
    const Eigen::RowVector2d pd = K * lu.inverse();  // eq. (24)
    return {pd(0), pd(1)};
}

Eigen::MatrixXd closedLoopA(const StateSpace& model, const Eigen::MatrixXd& K) {
    model.validate();
    if (K.rows() != model.inputs() || K.cols() != model.states())
        throw std::invalid_argument("closedLoopA: K must be inputs x states, got " + dims(K));
    return model.A - model.B * K;
}

StateSpace paperSagittalModel() {
    Eigen::Matrix2d A;
    A << -31.82, 14.83, 207.5, -221.3;  // eq. (19)
    return makeSiso(A, Eigen::Vector2d(-51.67, 720.2), Eigen::RowVector2d(1.185, 0.1683),
                    0.0);  // eq. (19)-(20)
}

}  // namespace stride::math
