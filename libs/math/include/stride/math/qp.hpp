// Dense strictly convex QP solver: Goldfarb–Idnani dual active-set method.
//
//   min  ½ xᵀ H x + gᵀ x
//   s.t. A_eq x = b_eq,   lb_in ≤ A_in x ≤ ub_in,   lb ≤ x ≤ ub
//
// H must be symmetric positive definite (a non-PD H gives kNotPositiveDefinite, not a crash).
// Infinite entries in lb_in / ub_in / lb / ub mean "no bound on that side"; a one-sided form
// C x ≤ d is lb_in = -inf, ub_in = d. Rows with lb_in == ub_in (and lb == ub) are treated as
// equalities. Written for the small dense problems of walking control (≈ 5–30 variables).
//
// Multiplier convention (returned in QpResult):
//   H x + g + A_eqᵀ y_eq + A_inᵀ y_in + y_bound = 0,
//   y_in[i] > 0 only if A_in[i] x = ub_in[i],  y_in[i] < 0 only if A_in[i] x = lb_in[i]
//   (same for y_bound with lb / ub); y_eq is free.
//
// After the first call with given sizes, further solves with the same sizes do not allocate
// (workspace and result vectors are reused).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

namespace stride::math {

inline constexpr double kQpInfinity = std::numeric_limits<double>::infinity();

enum class QpStatus : std::uint8_t {
    kOptimal,
    kInfeasible,           ///< contradictory bounds, inconsistent equalities or empty feasible set
    kMaxIterations,        ///< iteration limit hit; x is the last (dual feasible) iterate
    kInvalidInput,         ///< dimension mismatch, NaN/Inf in data, asymmetric H, lb = +inf ...
    kNotPositiveDefinite,  ///< Cholesky of H failed or H is numerically singular
};
const char* toString(QpStatus status);

/// Problem data. Sizes: H n×n, g n, A_eq m_eq×n, b_eq m_eq, A_in m_in×n, lb_in/ub_in m_in,
/// lb/ub n (or both empty for "no variable bounds"). Fill once with resize(), then overwrite the
/// entries every cycle: that keeps the solve allocation-free.
struct QpProblem {
    Eigen::MatrixXd H;
    Eigen::VectorXd g;
    Eigen::MatrixXd A_eq;
    Eigen::VectorXd b_eq;
    Eigen::MatrixXd A_in;
    Eigen::VectorXd lb_in;
    Eigen::VectorXd ub_in;
    Eigen::VectorXd lb;
    Eigen::VectorXd ub;

    /// Sizes every member; H, g, A, b zero, all bounds infinite.
    void resize(int num_variables, int num_equalities, int num_inequalities);
    int numVariables() const { return static_cast<int>(H.rows()); }
    int numEqualities() const { return static_cast<int>(A_eq.rows()); }
    int numInequalities() const { return static_cast<int>(A_in.rows()); }
};

/// One active single-sided inequality: row `index` of A_in (kInequality) or variable `index`
/// (kBound), at its upper (`upper` = true) or lower side.
struct QpActiveConstraint {
    enum class Kind : std::uint8_t { kInequality, kBound };
    Kind kind = Kind::kInequality;
    int index = 0;
    bool upper = false;
    bool operator==(const QpActiveConstraint&) const = default;
};
using QpActiveSet = std::vector<QpActiveConstraint>;

struct QpSettings {
    /// Dual iterations (constraint additions + removals in the main loop); 0 = automatic
    /// (10·(n + number of single-sided constraints) + 20).
    int max_iterations = 0;
    /// A constraint counts as satisfied when its violation ≤ tol·(1 + |b| + ‖a‖‖x‖).
    double feasibility_tolerance = 1e-11;
    /// A new constraint normal is linearly dependent on the active ones when the part of it
    /// outside their span (in the H⁻¹ metric) is below this fraction of its norm.
    double dependency_tolerance = 1e-10;
    /// Relative asymmetry ‖H − Hᵀ‖∞ / (1 + ‖H‖∞) above which H is rejected as invalid input.
    double symmetry_tolerance = 1e-9;
};

struct QpResult {
    QpStatus status = QpStatus::kInvalidInput;
    /// Static human-readable reason (what was wrong and where); "" when optimal.
    const char* message = "";
    Eigen::VectorXd x;
    Eigen::VectorXd y_eq;
    Eigen::VectorXd y_in;
    Eigen::VectorXd y_bound;
    double objective = 0.0;
    /// Main-loop iterations: each adds a violated constraint or removes a blocking one.
    /// Warm-start constraints are factorised directly and do not count.
    int iterations = 0;
    /// Warm-start constraints accepted into the initial working set (after removing those with
    /// negative multipliers).
    int warm_start_kept = 0;
    /// Active inequalities and bounds at the solution (no equalities, no lb == ub rows); pass it to
    /// the next solve as a warm start.
    QpActiveSet active_set;
};

class DenseQpSolver {
  public:
    explicit DenseQpSolver(const QpSettings& settings = {});

    /// Cold start from the unconstrained minimum.
    QpStatus solve(const QpProblem& problem, QpResult& result);
    /// Warm start: the constraints in `warm_start` are made active first (entries that do not
    /// exist in this problem, are unbounded or dependent are ignored), those with negative
    /// multipliers are released, then the dual iterations continue. Same optimum as a cold start.
    QpStatus solve(const QpProblem& problem, const QpActiveSet& warm_start, QpResult& result);

    const QpSettings& settings() const { return settings_; }
    void setSettings(const QpSettings& settings) { settings_ = settings; }

  private:
    QpStatus solveImpl(const QpProblem& p, const QpActiveSet* warm, QpResult& res);
    QpStatus fail(QpResult& res, QpStatus status, const char* message);
    void resizeWorkspace(int n, int m_eq, int m_in);
    // Constraint ids: [0, 2 m_in) general rows (2i lower, 2i+1 upper), then 2 per variable bound,
    // then equality rows.
    double constraintValue(const QpProblem& p, int id, const Eigen::VectorXd& x) const;
    double constraintRhs(const QpProblem& p, int id) const;
    double constraintNorm(int id) const;
    void computeD(const QpProblem& p, int id);  // d = Jᵀ n
    void computeStep();                         // z = J2 d2, r = R⁻¹ d1
    bool addToFactorisation();                  // uses d_; false when dependent
    void removeFromFactorisation(int position);
    void recomputePrimalDual(const QpProblem& p);  // EQP solution on the current working set
    double violationTolerance(const QpProblem& p, int id) const;
    void releaseSkipped();

    QpSettings settings_;
    int n_ = 0, m_eq_ = 0, m_in_ = 0, num_ids_ = 0;
    Eigen::LLT<Eigen::MatrixXd> llt_;
    Eigen::MatrixXd J_, R_;
    Eigen::VectorXd x_, d_, z_, r_, u_, rhs_, tmp_, row_norm_, np_;
    std::vector<int> active_;          // working set ids, in R column order
    std::vector<std::uint8_t> state_;  // per id: 0 free, 1 active, 2 equality / fixed, 3 unbounded
    int q_ = 0;                        // working set size
    int q_eq_ = 0;                     // leading equality-type entries of active_
};

}  // namespace stride::math
