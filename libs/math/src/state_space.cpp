#include "stride/math/state_space.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace stride::math {

namespace {
std::string dims(const Eigen::MatrixXd& m) {
    return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}
}  // namespace

void StateSpace::validate() const {
    const auto n = A.rows();
    auto fail = [&](const std::string& what) {
        throw std::invalid_argument("StateSpace: " + what + " (A " + dims(A) + ", B " + dims(B) +
                                    ", C " + dims(C) + ", D " + dims(D) +
                                    "); build A n x n, B n x m, C p x n, D p x m");
    };
    if (A.cols() != n || n == 0) fail("A must be square and non-empty");
    if (B.rows() != n) fail("B must have as many rows as A");
    if (C.cols() != n) fail("C must have as many columns as A");
    if (D.rows() != C.rows() || D.cols() != B.cols()) fail("D must be outputs x inputs");
    if (!A.allFinite() || !B.allFinite() || !C.allFinite() || !D.allFinite())
        fail("matrices contain NaN or Inf");
    if (!std::isfinite(dt_s) || dt_s < 0.0) fail("dt_s must be 0 (continuous) or > 0");
}

StateSpace makeSiso(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, const Eigen::RowVectorXd& C,
                    double D) {
    StateSpace s;
    s.A = A;
    s.B = B;
    s.C = C;
    s.D = Eigen::MatrixXd::Constant(1, 1, D);
    s.validate();
    return s;
}

Eigen::VectorXcd poles(const StateSpace& sys) {
    sys.validate();
    return Eigen::EigenSolver<Eigen::MatrixXd>(sys.A, false).eigenvalues();
}

StateSpace discretizeZoh(const StateSpace& c, double dt_s) {
    c.validate();
    if (c.isDiscrete()) throw std::invalid_argument("discretizeZoh: model is already discrete");
    if (!(dt_s > 0.0) || !std::isfinite(dt_s))
        throw std::invalid_argument("discretizeZoh: dt_s must be > 0, got " + std::to_string(dt_s));
    const auto n = c.states(), m = c.inputs();
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
    M.topLeftCorner(n, n) = c.A * dt_s;
    M.topRightCorner(n, m) = c.B * dt_s;
    const Eigen::MatrixXd E = M.exp();
    StateSpace d;
    d.A = E.topLeftCorner(n, n);
    d.B = E.topRightCorner(n, m);
    d.C = c.C;
    d.D = c.D;
    d.dt_s = dt_s;
    return d;
}

StateSpace continuousFromZoh(const StateSpace& d) {
    d.validate();
    if (!d.isDiscrete()) throw std::invalid_argument("continuousFromZoh: model is not discrete");
    const auto n = d.states();
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(d.A, false).eigenvalues();
    for (Eigen::Index i = 0; i < ev.size(); ++i) {
        if (std::abs(ev(i).imag()) < 1e-12 * (1.0 + std::abs(ev(i))) && ev(i).real() <= 0.0) {
            throw std::domain_error(
                "continuousFromZoh: discrete pole " + std::to_string(ev(i).real()) +
                " lies on the negative real axis, so no real continuous model matches it; "
                "sample faster or fit a lower-order model");
        }
    }
    StateSpace c;
    c.A = d.A.log() / d.dt_s;
    // Phi1 = int_0^dt e^(A s) ds from the augmented exponential, then B = Phi1^-1 Bd.
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    M.topLeftCorner(n, n) = c.A * d.dt_s;
    M.topRightCorner(n, n) = Eigen::MatrixXd::Identity(n, n) * d.dt_s;
    const Eigen::MatrixXd phi1 = M.exp().topRightCorner(n, n);
    c.B = phi1.fullPivLu().solve(d.B);
    c.C = d.C;
    c.D = d.D;
    c.dt_s = 0.0;
    return c;
}

Eigen::MatrixXd dcGain(const StateSpace& sys) {
    sys.validate();
    const auto n = sys.states();
    if (sys.isDiscrete()) {
        const Eigen::MatrixXd IA = Eigen::MatrixXd::Identity(n, n) - sys.A;
        return sys.C * IA.fullPivLu().solve(sys.B) + sys.D;
    }
    return -sys.C * sys.A.fullPivLu().solve(sys.B) + sys.D;
}

SecondOrderTf transferFunction2(const StateSpace& sys) {
    sys.validate();
    if (sys.states() != 2 || sys.inputs() != 1 || sys.outputs() != 1 || sys.isDiscrete()) {
        throw std::invalid_argument(
            "transferFunction2: needs a continuous 2-state SISO model, got " +
            std::to_string(sys.states()) + " states, " + std::to_string(sys.inputs()) +
            " inputs, " + std::to_string(sys.outputs()) + " outputs");
    }
    // adj(sI - A) = sI + A - tr(A) I for 2x2, so the numerator is s CB + C (A - tr(A) I) B.
    const double tr = sys.A.trace();
    SecondOrderTf tf;
    tf.a1 = -tr;
    tf.a0 = sys.A.determinant();
    tf.b1 = (sys.C * sys.B)(0, 0);
    tf.b0 = (sys.C * (sys.A - tr * Eigen::Matrix2d::Identity()) * sys.B)(0, 0);
    tf.d = sys.D(0, 0);
    // With D != 0 the numerator gains d (s^2 + a1 s + a0); callers keep d separately.
    return tf;
}

StateSpace observableCanonical(const SecondOrderTf& tf) {
    Eigen::Matrix2d A;
    A << -tf.a1, 1.0, -tf.a0, 0.0;
    return makeSiso(A, Eigen::Vector2d(tf.b1, tf.b0), Eigen::RowVector2d(1.0, 0.0), tf.d);
}

Eigen::MatrixXd simulateDiscrete(const StateSpace& d, const Eigen::MatrixXd& u,
                                 const Eigen::VectorXd& x0, Eigen::MatrixXd* states) {
    d.validate();
    if (!d.isDiscrete()) throw std::invalid_argument("simulateDiscrete: model is not discrete");
    if (u.cols() != d.inputs()) {
        throw std::invalid_argument("simulateDiscrete: u has " + std::to_string(u.cols()) +
                                    " columns, the model has " + std::to_string(d.inputs()) +
                                    " inputs");
    }
    const auto n = d.states();
    Eigen::VectorXd x = x0.size() == 0 ? Eigen::VectorXd::Zero(n) : x0;
    if (x.size() != n) throw std::invalid_argument("simulateDiscrete: x0 has the wrong size");
    Eigen::MatrixXd y(u.rows(), d.outputs());
    if (states) states->resize(u.rows(), n);
    for (Eigen::Index k = 0; k < u.rows(); ++k) {
        const Eigen::VectorXd uk = u.row(k).transpose();
        y.row(k) = (d.C * x + d.D * uk).transpose();
        if (states) states->row(k) = x.transpose();
        x = d.A * x + d.B * uk;
    }
    return y;
}

}  // namespace stride::math
