// Goldfarb–Idnani dual active-set method (Goldfarb & Idnani, Math. Programming 27, 1983),
// written from the paper's description. Notation: H = L Lᵀ, J = L⁻ᵀ Q with Jᵀ H J = I, and for the
// working set normals N: Jᵀ N = [R; 0] with R upper triangular. J = [J1 J2] (q | n − q columns).
// For a constraint nᵀx ≥ b entering: d = Jᵀ n, primal step z = J2 d2, dual step r = R⁻¹ d1.
#include "stride/math/qp.hpp"

#include <algorithm>
#include <cmath>

namespace stride::math {

namespace {

// kSkipped: violated only at rounding level and dependent on the working set; reconsidered
// whenever a constraint leaves the working set.
enum : std::uint8_t { kFree = 0, kActive = 1, kFixed = 2, kUnbounded = 3, kSkipped = 4 };

bool allFinite(const Eigen::MatrixXd& m) {
    return m.allFinite();
}

// Givens rotation zeroing b in (a, b): [c s; -s c] [a; b] = [h; 0].
inline void givens(double a, double b, double& c, double& s, double& h) {
    h = std::hypot(a, b);
    if (h == 0.0) {
        c = 1.0;
        s = 0.0;
    } else {
        c = a / h;
        s = b / h;
    }
}

}  // namespace

const char* toString(QpStatus status) {
    switch (status) {
        case QpStatus::kOptimal:
            return "optimal";
        case QpStatus::kInfeasible:
            return "infeasible";
        case QpStatus::kMaxIterations:
            return "max_iterations";
        case QpStatus::kInvalidInput:
            return "invalid_input";
        case QpStatus::kNotPositiveDefinite:
            return "not_positive_definite";
    }
    return "unknown";
}

void QpProblem::resize(int num_variables, int num_equalities, int num_inequalities) {
    H.setZero(num_variables, num_variables);
    g.setZero(num_variables);
    A_eq.setZero(num_equalities, num_variables);
    b_eq.setZero(num_equalities);
    A_in.setZero(num_inequalities, num_variables);
    lb_in.setConstant(num_inequalities, -kQpInfinity);
    ub_in.setConstant(num_inequalities, kQpInfinity);
    lb.setConstant(num_variables, -kQpInfinity);
    ub.setConstant(num_variables, kQpInfinity);
}

DenseQpSolver::DenseQpSolver(const QpSettings& settings) : settings_(settings) {}

QpStatus DenseQpSolver::solve(const QpProblem& problem, QpResult& result) {
    return solveImpl(problem, nullptr, result);
}

QpStatus DenseQpSolver::solve(const QpProblem& problem, const QpActiveSet& warm_start,
                              QpResult& result) {
    return solveImpl(problem, &warm_start, result);
}

QpStatus DenseQpSolver::fail(QpResult& res, QpStatus status, const char* message) {
    res.status = status;
    res.message = message;
    return status;
}

void DenseQpSolver::resizeWorkspace(int n, int m_eq, int m_in) {
    n_ = n;
    m_eq_ = m_eq;
    m_in_ = m_in;
    num_ids_ = 2 * m_in + 2 * n + m_eq;
    // Eigen resize is a no-op for unchanged sizes, std::vector::resize within capacity: no
    // allocation after the first call with these sizes.
    J_.resize(n, n);
    R_.resize(n, n);
    x_.resize(n);
    d_.resize(n);
    z_.resize(n);
    r_.resize(n);
    u_.resize(n);
    tmp_.resize(n);
    np_.resize(n);
    rhs_.resize(n);
    row_norm_.resize(m_in + m_eq);
    active_.resize(static_cast<std::size_t>(n));
    state_.resize(static_cast<std::size_t>(num_ids_));
}

double DenseQpSolver::constraintValue(const QpProblem& p, int id, const Eigen::VectorXd& x) const {
    if (id < 2 * m_in_) {
        const double v = p.A_in.row(id / 2).dot(x);
        return (id % 2 == 0) ? v : -v;
    }
    if (id < 2 * m_in_ + 2 * n_) {
        const int k = id - 2 * m_in_;
        return (k % 2 == 0) ? x[k / 2] : -x[k / 2];
    }
    return p.A_eq.row(id - 2 * m_in_ - 2 * n_).dot(x);
}

double DenseQpSolver::constraintRhs(const QpProblem& p, int id) const {
    if (id < 2 * m_in_) return (id % 2 == 0) ? p.lb_in[id / 2] : -p.ub_in[id / 2];
    if (id < 2 * m_in_ + 2 * n_) {
        const int k = id - 2 * m_in_;
        return (k % 2 == 0) ? p.lb[k / 2] : -p.ub[k / 2];
    }
    return p.b_eq[id - 2 * m_in_ - 2 * n_];
}

double DenseQpSolver::constraintNorm(int id) const {
    if (id < 2 * m_in_) return row_norm_[id / 2];
    if (id < 2 * m_in_ + 2 * n_) return 1.0;
    return row_norm_[m_in_ + id - 2 * m_in_ - 2 * n_];
}

double DenseQpSolver::violationTolerance(const QpProblem& p, int id) const {
    return settings_.feasibility_tolerance *
           (1.0 + std::abs(constraintRhs(p, id)) + constraintNorm(id) * x_.norm());
}

void DenseQpSolver::computeD(const QpProblem& p, int id) {
    if (id < 2 * m_in_) {
        np_ = p.A_in.row(id / 2).transpose();
        d_.noalias() = J_.transpose() * np_;
        if (id % 2 == 1) d_ = -d_;
    } else if (id < 2 * m_in_ + 2 * n_) {
        const int k = id - 2 * m_in_;
        d_ = J_.row(k / 2).transpose();
        if (k % 2 == 1) d_ = -d_;
    } else {
        np_ = p.A_eq.row(id - 2 * m_in_ - 2 * n_).transpose();
        d_.noalias() = J_.transpose() * np_;
    }
}

void DenseQpSolver::computeStep() {
    const int nf = n_ - q_;
    if (nf > 0) {
        z_.noalias() = J_.rightCols(nf) * d_.tail(nf);
    } else {
        z_.setZero();
    }
    if (q_ > 0) {
        auto r = r_.head(q_);
        r = d_.head(q_);
        R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(r);
    }
}

bool DenseQpSolver::addToFactorisation() {
    const double d_norm = d_.norm();
    const int nf = n_ - q_;
    if (nf <= 0) return false;
    const double d2_norm = d_.tail(nf).norm();
    if (d2_norm <= settings_.dependency_tolerance * std::max(d_norm, 1e-300)) return false;
    // Rotate d2 onto its first entry (bottom-up), applying the rotations to J's columns.
    for (int j = n_ - 1; j > q_; --j) {
        double c = 1.0, s = 0.0, h = 0.0;
        givens(d_[j - 1], d_[j], c, s, h);
        if (s == 0.0) continue;
        d_[j - 1] = h;
        d_[j] = 0.0;
        for (int i = 0; i < n_; ++i) {
            const double a = J_(i, j - 1);
            const double b = J_(i, j);
            J_(i, j - 1) = c * a + s * b;
            J_(i, j) = -s * a + c * b;
        }
    }
    R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
    return true;
}

void DenseQpSolver::removeFromFactorisation(int position) {
    // Drop column `position` of R; the columns after it make R upper Hessenberg, restored with
    // Givens rotations on rows (j, j+1), mirrored on J's columns.
    for (int j = position; j < q_ - 1; ++j) R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    for (int j = position; j < q_ - 1; ++j) {
        double c = 1.0, s = 0.0, h = 0.0;
        givens(R_(j, j), R_(j + 1, j), c, s, h);
        R_(j, j) = h;
        R_(j + 1, j) = 0.0;
        for (int k = j + 1; k < q_ - 1; ++k) {
            const double a = R_(j, k);
            const double b = R_(j + 1, k);
            R_(j, k) = c * a + s * b;
            R_(j + 1, k) = -s * a + c * b;
        }
        for (int i = 0; i < n_; ++i) {
            const double a = J_(i, j);
            const double b = J_(i, j + 1);
            J_(i, j) = c * a + s * b;
            J_(i, j + 1) = -s * a + c * b;
        }
    }
    for (int j = position; j < q_ - 1; ++j) {
        active_[static_cast<std::size_t>(j)] = active_[static_cast<std::size_t>(j + 1)];
        u_[j] = u_[j + 1];
    }
    --q_;
}

void DenseQpSolver::releaseSkipped() {
    for (auto& st : state_)
        if (st == kSkipped) st = kFree;
}

void DenseQpSolver::recomputePrimalDual(const QpProblem& p) {
    // EQP on the working set: x = J1 R⁻ᵀ b_A − J2 J2ᵀ g, u = R⁻¹ (R⁻ᵀ b_A + J1ᵀ g).
    const int nf = n_ - q_;
    tmp_.noalias() = J_.transpose() * p.g;
    if (q_ > 0) {
        auto a = rhs_.head(q_);
        for (int i = 0; i < q_; ++i) a[i] = constraintRhs(p, active_[static_cast<std::size_t>(i)]);
        R_.topLeftCorner(q_, q_).transpose().triangularView<Eigen::Lower>().solveInPlace(a);
        x_.noalias() = J_.leftCols(q_) * a;
        auto u = u_.head(q_);
        u = a + tmp_.head(q_);
        R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(u);
    } else {
        x_.setZero();
    }
    if (nf > 0) x_.noalias() -= J_.rightCols(nf) * tmp_.tail(nf);
}

QpStatus DenseQpSolver::solveImpl(const QpProblem& p, const QpActiveSet* warm, QpResult& res) {
    res.iterations = 0;
    res.warm_start_kept = 0;
    res.objective = 0.0;
    res.message = "";
    res.active_set.clear();
    res.active_set.reserve(static_cast<std::size_t>(std::max<Eigen::Index>(p.H.rows(), 0)));

    // ---- validation -----------------------------------------------------------------------
    const Eigen::Index n = p.H.rows();
    if (n <= 0 || p.H.cols() != n)
        return fail(res, QpStatus::kInvalidInput, "QP: H must be square and non-empty");
    if (p.g.size() != n) return fail(res, QpStatus::kInvalidInput, "QP: g size differs from H");
    if (p.A_eq.rows() > 0 && p.A_eq.cols() != n)
        return fail(res, QpStatus::kInvalidInput, "QP: A_eq column count differs from H");
    if (p.b_eq.size() != p.A_eq.rows())
        return fail(res, QpStatus::kInvalidInput, "QP: b_eq size differs from A_eq rows");
    if (p.A_in.rows() > 0 && p.A_in.cols() != n)
        return fail(res, QpStatus::kInvalidInput, "QP: A_in column count differs from H");
    if (p.lb_in.size() != p.A_in.rows() || p.ub_in.size() != p.A_in.rows())
        return fail(res, QpStatus::kInvalidInput, "QP: lb_in/ub_in sizes differ from A_in rows");
    const bool has_bounds = p.lb.size() > 0 || p.ub.size() > 0;
    if (has_bounds && (p.lb.size() != n || p.ub.size() != n))
        return fail(res, QpStatus::kInvalidInput, "QP: lb/ub must both have n entries or be empty");
    if (!allFinite(p.H) || !p.g.allFinite())
        return fail(res, QpStatus::kInvalidInput, "QP: NaN or Inf in H or g");
    if (!allFinite(p.A_eq) || !p.b_eq.allFinite() || !allFinite(p.A_in))
        return fail(res, QpStatus::kInvalidInput, "QP: NaN or Inf in A_eq, b_eq or A_in");
    const auto bad_bounds = [](const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
        for (Eigen::Index i = 0; i < lo.size(); ++i) {
            if (std::isnan(lo[i]) || std::isnan(hi[i]) || lo[i] == kQpInfinity ||
                hi[i] == -kQpInfinity)
                return true;
        }
        return false;
    };
    if (bad_bounds(p.lb_in, p.ub_in) || (has_bounds && bad_bounds(p.lb, p.ub)))
        return fail(res, QpStatus::kInvalidInput,
                    "QP: NaN bound, lower bound +inf or upper bound -inf (use -inf/+inf for none)");
    const double h_norm = p.H.cwiseAbs().rowwise().sum().maxCoeff();
    if ((p.H - p.H.transpose()).cwiseAbs().rowwise().sum().maxCoeff() >
        settings_.symmetry_tolerance * (1.0 + h_norm))
        return fail(res, QpStatus::kInvalidInput, "QP: H is not symmetric");

    const int ni = static_cast<int>(n);
    const int m_eq = static_cast<int>(p.A_eq.rows());
    const int m_in = static_cast<int>(p.A_in.rows());
    resizeWorkspace(ni, m_eq, m_in);
    res.x.resize(n);
    res.y_eq.resize(m_eq);
    res.y_in.resize(m_in);
    res.y_bound.resize(n);
    res.x.setZero();
    res.y_eq.setZero();
    res.y_in.setZero();
    res.y_bound.setZero();

    for (int i = 0; i < m_in; ++i) {
        const double lo = p.lb_in[i], hi = p.ub_in[i];
        if (lo > hi + settings_.feasibility_tolerance * (1.0 + std::abs(lo) + std::abs(hi)))
            return fail(res, QpStatus::kInfeasible, "QP: lb_in > ub_in (contradictory row bounds)");
        row_norm_[i] = p.A_in.row(i).norm();
    }
    for (int i = 0; i < m_eq; ++i) row_norm_[m_in + i] = p.A_eq.row(i).norm();
    for (int i = 0; has_bounds && i < ni; ++i) {
        const double lo = p.lb[i], hi = p.ub[i];
        if (lo > hi + settings_.feasibility_tolerance * (1.0 + std::abs(lo) + std::abs(hi)))
            return fail(res, QpStatus::kInfeasible, "QP: lb > ub (contradictory variable bounds)");
    }

    // ---- factorisation and unconstrained minimum ---------------------------------------------
    llt_.compute(p.H);
    if (llt_.info() != Eigen::Success)
        return fail(res, QpStatus::kNotPositiveDefinite, "QP: Cholesky of H failed (H not PD)");
    {
        const auto L = llt_.matrixL();
        const double dmax = llt_.matrixLLT().diagonal().cwiseAbs().maxCoeff();
        const double dmin = llt_.matrixLLT().diagonal().cwiseAbs().minCoeff();
        if (!(dmin > 1e-13 * dmax))
            return fail(res, QpStatus::kNotPositiveDefinite,
                        "QP: H is numerically singular (regularise it)");
        J_.setIdentity();
        L.transpose().solveInPlace(J_);  // J = L⁻ᵀ
    }
    q_ = 0;
    q_eq_ = 0;
    recomputePrimalDual(p);  // x = −H⁻¹ g

    // Constraint states.
    for (int id = 0; id < num_ids_; ++id) state_[static_cast<std::size_t>(id)] = kFree;
    for (int i = 0; i < m_in; ++i) {
        auto& lo = state_[static_cast<std::size_t>(2 * i)];
        auto& hi = state_[static_cast<std::size_t>(2 * i + 1)];
        if (p.lb_in[i] == -kQpInfinity) lo = kUnbounded;
        if (p.ub_in[i] == kQpInfinity) hi = kUnbounded;
        if (row_norm_[i] == 0.0) {
            // Zero row: 0 within [lb, ub] or the problem is infeasible.
            if (p.lb_in[i] > settings_.feasibility_tolerance ||
                p.ub_in[i] < -settings_.feasibility_tolerance)
                return fail(res, QpStatus::kInfeasible,
                            "QP: zero row of A_in with 0 outside bounds");
            lo = hi = kUnbounded;
        }
    }
    for (int j = 0; j < ni; ++j) {
        auto& lo = state_[static_cast<std::size_t>(2 * m_in + 2 * j)];
        auto& hi = state_[static_cast<std::size_t>(2 * m_in + 2 * j + 1)];
        if (!has_bounds || p.lb[j] == -kQpInfinity) lo = kUnbounded;
        if (!has_bounds || p.ub[j] == kQpInfinity) hi = kUnbounded;
    }

    // ---- equalities (incl. lb == ub rows): full primal steps, free-sign multipliers ----------
    const auto add_equality_step = [&](int id) -> int {
        computeD(p, id);
        computeStep();
        const double s = constraintValue(p, id, x_) - constraintRhs(p, id);
        const int nf = ni - q_;
        const double d2n = nf > 0 ? d_.tail(nf).norm() : 0.0;
        if (d2n <= settings_.dependency_tolerance * std::max(d_.norm(), 1e-300)) {
            return std::abs(s) <= 1e3 * violationTolerance(p, id) ? 0 : -1;
        }
        const double t = -s / (d2n * d2n);  // zᵀn = ‖d2‖²
        x_ += t * z_;
        if (q_ > 0) u_.head(q_) -= t * r_.head(q_);
        addToFactorisation();
        active_[static_cast<std::size_t>(q_)] = id;
        u_[q_] = t;
        ++q_;
        return 1;
    };
    for (int i = 0; i < m_eq; ++i) {
        const int id = 2 * m_in + 2 * ni + i;
        state_[static_cast<std::size_t>(id)] = kFixed;
        if (add_equality_step(id) < 0)
            return fail(res, QpStatus::kInfeasible, "QP: inconsistent (dependent) equalities");
    }
    const auto fix_two_sided = [&](int id_lo, double lo, double hi) -> int {
        if (lo != hi) return 0;
        state_[static_cast<std::size_t>(id_lo)] = kFixed;
        state_[static_cast<std::size_t>(id_lo + 1)] = kFixed;
        return add_equality_step(id_lo) < 0 ? -1 : 0;
    };
    for (int i = 0; i < m_in; ++i) {
        if (row_norm_[i] == 0.0) continue;
        if (fix_two_sided(2 * i, p.lb_in[i], p.ub_in[i]) < 0)
            return fail(res, QpStatus::kInfeasible,
                        "QP: lb_in == ub_in row inconsistent with the equalities");
    }
    for (int j = 0; has_bounds && j < ni; ++j) {
        if (fix_two_sided(2 * m_in + 2 * j, p.lb[j], p.ub[j]) < 0)
            return fail(res, QpStatus::kInfeasible,
                        "QP: fixed variable (lb == ub) inconsistent with the equalities");
    }
    q_eq_ = q_;
    if (q_ > 0) recomputePrimalDual(p);  // exact EQP point, free of step round-off

    // ---- warm start: factorise the given working set, release negative multipliers ------------
    if (warm != nullptr && !warm->empty()) {
        for (const auto& c : *warm) {
            int id = -1;
            if (c.kind == QpActiveConstraint::Kind::kInequality && c.index >= 0 && c.index < m_in)
                id = 2 * c.index + (c.upper ? 1 : 0);
            else if (c.kind == QpActiveConstraint::Kind::kBound && c.index >= 0 && c.index < ni)
                id = 2 * m_in + 2 * c.index + (c.upper ? 1 : 0);
            if (id < 0 || state_[static_cast<std::size_t>(id)] != kFree || q_ >= ni) continue;
            computeD(p, id);
            if (!addToFactorisation()) continue;
            active_[static_cast<std::size_t>(q_)] = id;
            state_[static_cast<std::size_t>(id)] = kActive;
            ++q_;
        }
        if (q_ > q_eq_) {
            recomputePrimalDual(p);
            for (;;) {
                int worst = -1;
                double worst_u = 0.0;
                for (int i = q_eq_; i < q_; ++i) {
                    if (u_[i] < worst_u) {
                        worst_u = u_[i];
                        worst = i;
                    }
                }
                if (worst < 0) break;
                state_[static_cast<std::size_t>(active_[static_cast<std::size_t>(worst)])] = kFree;
                removeFromFactorisation(worst);
                recomputePrimalDual(p);
                releaseSkipped();
            }
        }
        res.warm_start_kept = q_ - q_eq_;
    }

    // ---- dual iterations ---------------------------------------------------------------------
    const int num_single = 2 * m_in + 2 * ni;
    const int max_iter =
        settings_.max_iterations > 0 ? settings_.max_iterations : 10 * (ni + num_single) + 20;
    int refinements = 0;
    for (;;) {
        // Most violated inactive constraint (violation normalised by ‖n‖).
        int p_id = -1;
        double worst = 0.0;
        for (int id = 0; id < num_single; ++id) {
            if (state_[static_cast<std::size_t>(id)] != kFree) continue;
            const double s = constraintValue(p, id, x_) - constraintRhs(p, id);
            if (s >= -violationTolerance(p, id)) continue;
            const double sn = s / constraintNorm(id);
            if (sn < worst) {
                worst = sn;
                p_id = id;
            }
        }
        if (p_id < 0) {
            // Candidate optimum: recompute x, u exactly on the working set to shed accumulated
            // update error, then re-check (rarely changes anything).
            recomputePrimalDual(p);
            bool clean = true;
            for (int id = 0; id < num_single && clean; ++id) {
                if (state_[static_cast<std::size_t>(id)] != kFree) continue;
                if (constraintValue(p, id, x_) - constraintRhs(p, id) < -violationTolerance(p, id))
                    clean = false;
            }
            int neg = -1;
            for (int i = q_eq_; i < q_; ++i) {
                if (u_[i] < 0.0 && (neg < 0 || u_[i] < u_[neg])) neg = i;
            }
            if (neg >= 0 && u_[neg] < -1e-9 * (1.0 + u_.head(q_).cwiseAbs().maxCoeff())) {
                state_[static_cast<std::size_t>(active_[static_cast<std::size_t>(neg)])] = kFree;
                removeFromFactorisation(neg);
                recomputePrimalDual(p);
                releaseSkipped();
                clean = false;
            }
            if (clean || ++refinements > 3) break;
            continue;
        }
        // Add p_id, with partial (dual) steps dropping blocking constraints.
        double u_p = 0.0;
        for (;;) {
            if (res.iterations >= max_iter) {
                res.x = x_;
                return fail(res, QpStatus::kMaxIterations, "QP: iteration limit reached");
            }
            ++res.iterations;
            computeD(p, p_id);
            computeStep();
            const int nf = ni - q_;
            const double d2n = nf > 0 ? d_.tail(nf).norm() : 0.0;
            const bool has_primal =
                d2n > settings_.dependency_tolerance * std::max(d_.norm(), 1e-300);
            // Partial step: largest t keeping active inequality multipliers ≥ 0.
            double t1 = kQpInfinity;
            int block = -1;
            for (int i = q_eq_; i < q_; ++i) {
                if (r_[i] > 0.0) {
                    const double ti = u_[i] / r_[i];
                    if (ti < t1) {
                        t1 = ti;
                        block = i;
                    }
                }
            }
            const double s = constraintValue(p, p_id, x_) - constraintRhs(p, p_id);
            const double t2 = has_primal ? -s / (d2n * d2n) : kQpInfinity;
            const double t = std::min(t1, t2);
            if (t == kQpInfinity) {
                if (std::abs(s) <= 1e4 * violationTolerance(p, p_id)) {
                    state_[static_cast<std::size_t>(p_id)] = kSkipped;
                    break;
                }
                res.x = x_;
                return fail(res, QpStatus::kInfeasible,
                            "QP: constraints have no common feasible point");
            }
            if (has_primal) x_ += t * z_;
            if (q_ > 0) u_.head(q_) -= t * r_.head(q_);
            u_p += t;
            if (has_primal && t2 <= t1) {
                // Full step: p_id becomes active.
                if (!addToFactorisation()) {
                    // Numerically dependent after all: treat as satisfied.
                    state_[static_cast<std::size_t>(p_id)] = kUnbounded;
                    break;
                }
                active_[static_cast<std::size_t>(q_)] = p_id;
                u_[q_] = u_p;
                state_[static_cast<std::size_t>(p_id)] = kActive;
                ++q_;
                break;
            }
            // Partial step: drop the blocking constraint and retry p_id.
            state_[static_cast<std::size_t>(active_[static_cast<std::size_t>(block)])] = kFree;
            removeFromFactorisation(block);
            releaseSkipped();
        }
    }

    // ---- outputs --------------------------------------------------------------------------
    res.x = x_;
    for (int i = 0; i < q_; ++i) {
        const int id = active_[static_cast<std::size_t>(i)];
        const double ui = u_[i];
        if (id < 2 * m_in) {
            res.y_in[id / 2] = (id % 2 == 0) ? -ui : ui;
            if (i >= q_eq_)
                res.active_set.push_back(
                    {QpActiveConstraint::Kind::kInequality, id / 2, id % 2 == 1});
        } else if (id < 2 * m_in + 2 * ni) {
            const int k = id - 2 * m_in;
            res.y_bound[k / 2] = (k % 2 == 0) ? -ui : ui;
            if (i >= q_eq_)
                res.active_set.push_back({QpActiveConstraint::Kind::kBound, k / 2, k % 2 == 1});
        } else {
            res.y_eq[id - 2 * m_in - 2 * ni] = -ui;
        }
    }
    tmp_.noalias() = p.H * x_;
    res.objective = 0.5 * x_.dot(tmp_) + p.g.dot(x_);
    res.status = QpStatus::kOptimal;
    return res.status;
}

}  // namespace stride::math
