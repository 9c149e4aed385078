#include "gait_nlp.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>

namespace stride::hzd::tool {

GaitProblem::GaitProblem(const model::RobotModel& model, const BipedRoles& roles, int torso_link,
                         const GaitSpec& spec)
    : model_(model),
      roles_(roles),
      spec_(spec),
      eval_(model, roles, spec.sole, torso_link),
      n_(model.numDofs()) {}

namespace {
constexpr int kImpactRows = 14 + 6 + 3 + 6;  // periodicity, touchdown pose, impulse, rates
constexpr int kSampleRows = 13;
double samplePhase(int k, int K) {
    return 0.5 * (1.0 - std::cos(M_PI * k / (K - 1)));
}
// (4 s (1 − s))²: 1 at mid-step, flat (zero slope) at lift-off and touchdown, so that the
// required height does not force a vertical sole velocity at the impacts.
double clearanceProfile(double s) {
    return 16.0 * s * s * (1.0 - s) * (1.0 - s);
}
}  // namespace

std::string GaitProblem::rowName(int i) {
    static const char* impact[] = {"swing x",
                                   "swing y",
                                   "swing z",
                                   "swing roll",
                                   "swing pitch",
                                   "swing yaw",
                                   "impulse z",
                                   "impulse friction",
                                   "old foot lift",
                                   "touchdown sink rate",
                                   "touchdown roll rate",
                                   "touchdown pitch rate",
                                   "touchdown yaw rate",
                                   "touchdown slip x",
                                   "touchdown slip y"};
    static const char* sample[] = {
        "zmp x",    "zmp y",    "Fz",       "friction",   "theta rate",  "corner 0", "corner 1",
        "corner 2", "corner 3", "feet gap", "torso roll", "torso pitch", "knee bend"};
    if (i < 14) return "velocity periodicity joint " + std::to_string(i);
    if (i < kImpactRows) return impact[i - 14];
    const int k = (i - kImpactRows) / kSampleRows;
    return std::string(sample[(i - kImpactRows) % kSampleRows]) + " at sample " + std::to_string(k);
}

int GaitProblem::numConstraints() const {
    return kImpactRows + kSampleRows * spec_.samples;
}

void GaitProblem::pack(const Eigen::MatrixXd& alpha, double T, Eigen::VectorXd& x) const {
    const int M = spec_.degree;
    x.resize(numVariables());
    for (int j = 1; j <= M; ++j) x.segment(n_ * (j - 1), n_) = alpha.col(j);
    x[n_ * M] = T;
}

void GaitProblem::unpack(const Eigen::VectorXd& x, Eigen::MatrixXd& alpha, double& T) const {
    const int M = spec_.degree;
    alpha.resize(n_, M + 1);
    for (int j = 1; j <= M; ++j) alpha.col(j) = x.segment(n_ * (j - 1), n_);
    alpha.col(0) = roles_.legExchange() * alpha.col(M);  // eq. (7), positions
    T = x[n_ * M];
}

double GaitProblem::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) const {
    Eigen::MatrixXd alpha;
    double T = 0.0;
    unpack(x, alpha, T);
    g.resize(numConstraints());
    GaitImpact imp;
    eval_.impact(alpha, T, imp);
    int row = 0;
    g.segment(row, 14) = imp.velocity_residual * T;  // scaled to rad per unit phase
    row += 14;
    GaitSample end;
    eval_.sample(alpha, T, 1.0, end);
    g[row++] = end.swing_position_m.x() - spec_.step_length_m;
    g[row++] = end.swing_position_m.y() + spec_.step_width_m;
    g[row++] = end.swing_position_m.z();
    g.segment(row, 3) = end.swing_rpy_rad;
    row += 3;
    const double mg = model_.totalMass() * model::kStandardGravity_m_s2;
    const Eigen::Vector3d& J = imp.impact.impulse_ns;
    g[row++] = J.z() / (model_.totalMass() * 1.0);  // m/s: upward impulse
    g[row++] = (spec_.friction * spec_.friction * J.z() * J.z() - J.head<2>().squaredNorm()) /
               (model_.totalMass() * model_.totalMass());
    g[row++] = imp.impact.old_foot_velocity_m_s.z();
    // What the swing foot brings into the impact (bounded in bounds() when the spec asks).
    g[row++] = -end.swing_velocity_m_s.z();
    g[row++] = end.swing_angular_velocity_rad_s.x();
    g[row++] = end.swing_angular_velocity_rad_s.y();
    g[row++] = end.swing_angular_velocity_rad_s.z();
    g[row++] = end.swing_velocity_m_s.x();
    g[row++] = end.swing_velocity_m_s.y();

    const int K = spec_.samples;
    double cost = 0.0;
    GaitSample smp;
    for (int k = 0; k < K; ++k) {
        const double s = samplePhase(k, K);
        // Trapezoidal weights on the non-uniform phases.
        const double w =
            0.5 * (samplePhase(std::min(k + 1, K - 1), K) - samplePhase(std::max(k - 1, 0), K));
        eval_.sample(alpha, T, s, smp);
        cost += w * (spec_.torque_weight * T / spec_.step_length_m * smp.tau.squaredNorm() +
                     spec_.torso_weight * smp.torso_roll_pitch_rad.squaredNorm());
        const Eigen::Vector3d& F = smp.wrench.force_n;
        const double fz = std::max(F.z(), 1e-3 * mg);
        // ZMP from the wrench with F_z floored: smooth where it matters (F_z ≥ r m g is imposed).
        const double pz = -spec_.sole.height_m;
        g[row++] = (pz * F.x() - smp.wrench.moment_nm.y()) / fz;
        g[row++] = (smp.wrench.moment_nm.x() + pz * F.y()) / fz;
        g[row++] = F.z() / mg;
        g[row++] = (spec_.friction * spec_.friction * F.z() * F.z() - F.head<2>().squaredNorm()) /
                   (mg * mg);
        g[row++] = smp.theta_rate;
        for (int c = 0; c < 4; ++c) {
            g[row++] = smp.swing_corner_heights_m[c] - spec_.clearance_m * clearanceProfile(s);
        }
        g[row++] = -smp.swing_position_m.y();
        g[row++] = smp.torso_roll_pitch_rad.x();
        g[row++] = smp.torso_roll_pitch_rad.y();
        // The stance knee stays bent the way the guess bends it (makeInitialGuess): no passage
        // through the straight-leg singularity.
        const int knee = roles_.roles(stride::common::Side::kLeft).stance_knee;
        g[row++] = smp.q[knee] * (model_.dofJoint(knee).upper_rad > 0.4 ? 1.0 : -1.0);
    }
    return cost;
}

void GaitProblem::bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
                         Eigen::VectorXd& gu) const {
    const int M = spec_.degree;
    const Eigen::VectorXd lo = model_.lowerLimits(), hi = model_.upperLimits();
    xl.resize(numVariables());
    xu.resize(numVariables());
    // Bézier convex hull: coefficient bounds keep the joint inside its limits.
    for (int j = 1; j <= M; ++j) {
        for (int i = 0; i < n_; ++i) {
            xl[n_ * (j - 1) + i] = std::isfinite(lo[i]) ? lo[i] : -M_PI;
            xu[n_ * (j - 1) + i] = std::isfinite(hi[i]) ? hi[i] : M_PI;
        }
    }
    xl[n_ * M] = spec_.duration_min_s;
    xu[n_ * M] = spec_.duration_max_s;
    gl.setZero(numConstraints());
    gu.setZero(numConstraints());
    const double inf = 1e19;
    int row = 20;
    gl.segment(row, 3).setZero();
    gu.segment(row, 3).setConstant(inf);
    row += 3;
    // A negative spec value leaves the row free.
    const auto bound = [&](double limit, bool one_sided) {
        const double b = limit < 0.0 ? inf : limit;
        gl[row] = one_sided ? -inf : -b, gu[row++] = b;
    };
    bound(spec_.touchdown_max_sink_m_s, true);
    if (spec_.touchdown_min_sink_m_s > 0.0) gl[row - 1] = spec_.touchdown_min_sink_m_s;
    bound(spec_.touchdown_max_rotation_rad_s, false);
    bound(spec_.touchdown_max_rotation_rad_s, false);
    bound(spec_.touchdown_max_yaw_rate_rad_s, false);
    bound(spec_.touchdown_max_slip_m_s, false);
    bound(spec_.touchdown_max_slip_m_s, false);
    const SoleGeometry& sole = spec_.sole;
    const double mgn = spec_.zmp_margin_m;
    for (int k = 0; k < spec_.samples; ++k) {
        gl[row] = sole.x_min_m + mgn, gu[row++] = sole.x_max_m - mgn;
        gl[row] = sole.y_min_m + mgn, gu[row++] = sole.y_max_m - mgn;
        gl[row] = spec_.min_normal_force_ratio, gu[row++] = inf;
        gl[row] = 0.0, gu[row++] = inf;
        gl[row] = spec_.min_theta_rate_rad_s, gu[row++] = inf;
        // The ends are the two impacts (the swing sole on the ground): only inside the step.
        for (int c = 0; c < 4; ++c) {
            gl[row] = (k == 0 || k == spec_.samples - 1) ? -inf : 0.0, gu[row++] = inf;
        }
        gl[row] = spec_.min_feet_gap_m, gu[row++] = inf;
        gl[row] = -spec_.max_torso_tilt_rad, gu[row++] = spec_.max_torso_tilt_rad;
        gl[row] = -spec_.max_torso_tilt_rad, gu[row++] = spec_.max_torso_tilt_rad;
        gl[row] = 0.05, gu[row++] = inf;
    }
}

namespace {

constexpr double kFeasibleTol = 1e-6;

class IpoptAdapter : public Ipopt::TNLP {
  public:
    IpoptAdapter(const GaitProblem& p, const Eigen::VectorXd& x0) : p_(p), x0_(x0) {
        p_.bounds(xl_, xu_, gl_, gu_);
    }
    GaitNlpResult result;

    bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                      IndexStyleEnum& style) override {
        n = p_.numVariables();
        m = p_.numConstraints();
        nnz_jac = n * m;  // dense
        nnz_h = 0;
        style = C_STYLE;
        return true;
    }
    bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m,
                         Ipopt::Number* gl, Ipopt::Number* gu) override {
        for (int i = 0; i < n; ++i) xl[i] = xl_[i], xu[i] = xu_[i];
        for (int i = 0; i < m; ++i) gl[i] = gl_[i], gu[i] = gu_[i];
        return true;
    }
    bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*,
                            Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
        for (int i = 0; i < n; ++i) x[i] = std::clamp(x0_[i], xl_[i], xu_[i]);
        return true;
    }
    bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
        update(n, x);
        f = f_;
        return std::isfinite(f_);
    }
    bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
        update(n, x);
        derivatives();
        for (int i = 0; i < n; ++i) grad[i] = grad_[i];
        return true;
    }
    bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
                Ipopt::Number* g) override {
        update(n, x);
        for (int i = 0; i < m; ++i) g[i] = g_[i];
        return g_.allFinite();
    }
    bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index,
                    Ipopt::Index* irow, Ipopt::Index* jcol, Ipopt::Number* values) override {
        if (values == nullptr) {
            int k = 0;
            for (int r = 0; r < m; ++r) {
                for (int c = 0; c < n; ++c, ++k) irow[k] = r, jcol[k] = c;
            }
            return true;
        }
        update(n, x);
        derivatives();
        int k = 0;
        for (int r = 0; r < m; ++r) {
            for (int c = 0; c < n; ++c, ++k) values[k] = jac_(r, c);
        }
        return true;
    }
    void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                           const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index m,
                           const Ipopt::Number* g, const Ipopt::Number*, Ipopt::Number obj,
                           const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
        Eigen::VectorXd xv = Eigen::Map<const Eigen::VectorXd>(x, n);
        double viol = 0.0;
        for (int i = 0; i < m; ++i) viol = std::max({viol, gl_[i] - g[i], g[i] - gu_[i]});
        result.status = static_cast<int>(status);
        result.optimal = (status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT) &&
                         viol < kFeasibleTol;
        result.objective = obj;
        result.max_violation = viol;
        // A reference must be feasible; optimality (energy) is secondary: when IPOPT stops without
        // its optimality test, the best feasible iterate is kept and reported as such.
        if (!result.optimal && have_best_) {
            xv = best_x_;
            result.objective = best_f_;
            result.max_violation = best_viol_;
        }
        p_.unpack(xv, result.alpha, result.duration_s);
        result.converged = result.optimal || have_best_;
    }

  private:
    void update(int n, const Ipopt::Number* x) {
        Eigen::Map<const Eigen::VectorXd> xv(x, n);
        if (have_ && xv == x_) return;
        x_ = xv;
        f_ = p_.evaluate(x_, g_);
        have_ = true;
        have_derivs_ = false;
        // Keep the best feasible point seen: with finite-difference derivatives and a quasi-Newton
        // Hessian the iterates can leave the feasible set again late in the solve.
        double viol = 0.0;
        for (Eigen::Index i = 0; i < g_.size(); ++i)
            viol = std::max({viol, gl_[i] - g_[i], g_[i] - gu_[i]});
        if (std::isfinite(f_) && viol < kFeasibleTol && (!have_best_ || f_ < best_f_)) {
            best_x_ = x_;
            best_f_ = f_;
            best_viol_ = viol;
            have_best_ = true;
        }
    }
    void derivatives() {
        if (have_derivs_) return;
        const int n = static_cast<int>(x_.size());
        grad_.resize(n);
        jac_.resize(g_.size(), n);
        // Central differences: O(h²) truncation, so the optimality test is not limited by
        // derivative noise as with forward differences.
        Eigen::VectorXd xp = x_, gp, gm;
        for (int i = 0; i < n; ++i) {
            const double h = 1e-5 * std::max(1.0, std::abs(x_[i]));
            xp[i] = x_[i] + h;
            const double fp = p_.evaluate(xp, gp);
            xp[i] = x_[i] - h;
            const double fm = p_.evaluate(xp, gm);
            grad_[i] = (fp - fm) / (2 * h);
            jac_.col(i) = (gp - gm) / (2 * h);
            xp[i] = x_[i];
        }
        have_derivs_ = true;
    }
    const GaitProblem& p_;
    Eigen::VectorXd x0_, xl_, xu_, gl_, gu_;
    Eigen::VectorXd x_, g_, grad_;
    Eigen::MatrixXd jac_;
    double f_ = 0.0;
    bool have_ = false, have_derivs_ = false;
    Eigen::VectorXd best_x_;
    double best_f_ = 0.0, best_viol_ = 0.0;
    bool have_best_ = false;
};

}  // namespace

GaitNlpResult solveGait(const GaitProblem& problem, const Eigen::MatrixXd& alpha0, double T0,
                        int print_level) {
    Eigen::VectorXd x0;
    problem.pack(alpha0, T0, x0);
    Ipopt::SmartPtr<IpoptAdapter> nlp = new IpoptAdapter(problem, x0);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetIntegerValue("print_level", print_level);
    app->Options()->SetStringValue("hessian_approximation", "limited-memory");
    app->Options()->SetStringValue("mu_strategy", "adaptive");
    app->Options()->SetIntegerValue("max_iter", problem.spec().max_iterations);
    app->Options()->SetNumericValue("tol", 1e-6);
    app->Options()->SetNumericValue("constr_viol_tol", 1e-7);
    app->Options()->SetNumericValue("acceptable_tol", 1e-2);
    app->Options()->SetNumericValue("acceptable_dual_inf_tol", 1e10);
    app->Options()->SetNumericValue("acceptable_compl_inf_tol", 1e-3);
    app->Options()->SetNumericValue("acceptable_constr_viol_tol", 1e-7);
    app->Options()->SetNumericValue("acceptable_obj_change_tol", 1e-5);
    app->Options()->SetIntegerValue("acceptable_iter", 10);
    app->Options()->SetStringValue("sb", "yes");  // no banner
    if (app->Initialize() != Ipopt::Solve_Succeeded) return {};
    app->OptimizeTNLP(nlp);
    return nlp->result;
}

}  // namespace stride::hzd::tool
