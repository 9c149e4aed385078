#include "stride/tune/tune.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "stride/math/rotations.hpp"

namespace stride::tune {

namespace {

std::string fmtPoles(const Eigen::VectorXcd& p) {
    std::ostringstream s;
    s << std::setprecision(5);
    for (Eigen::Index i = 0; i < p.size(); ++i) {
        if (i) s << ", ";
        s << p(i).real();
        if (std::abs(p(i).imag()) > 1e-9)
            s << (p(i).imag() > 0 ? " + " : " - ") << std::abs(p(i).imag()) << "i";
    }
    s << "  (|p| = ";
    for (Eigen::Index i = 0; i < p.size(); ++i) s << (i ? ", " : "") << std::abs(p(i));
    s << " rad/s)";
    return s.str();
}

double rms(const std::vector<double>& v) {
    if (v.empty()) return 0.0;
    double m = 0.0, s = 0.0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size()));
}

std::string fmtMatrix(const Eigen::MatrixXd& m, const std::string& indent) {
    std::ostringstream s;
    s << std::setprecision(6);
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        s << indent << "[";
        for (Eigen::Index c = 0; c < m.cols(); ++c)
            s << (c ? ", " : " ") << std::setw(12) << m(r, c);
        s << " ]\n";
    }
    return s.str();
}

}  // namespace

LqrTuning tuneModel(const math::StateSpace& model, const Eigen::VectorXd& x_max, double u_max) {
    LqrTuning t;
    t.model = model;
    t.open_loop_poles = math::poles(model);
    t.x_max = x_max;
    t.u_max = u_max;
    t.Q = math::brysonWeights(x_max);  // eq. (23), Bryson's rule
    t.R = math::brysonWeights(Eigen::VectorXd::Constant(1, u_max));
    t.lqr = math::solveCare(model.A, model.B, t.Q, t.R);
    t.pd = math::stateFeedbackToPd(model, t.lqr.K.row(0));              // eq. (24)
    const Eigen::RowVectorXd K = math::pdToStateFeedback(model, t.pd);  // eq. (22)
    t.pd_closed_loop_poles =
        Eigen::EigenSolver<Eigen::MatrixXd>(math::closedLoopA(model, K), false).eigenvalues();
    return t;
}

std::vector<double> removePhaseLocked(const std::vector<double>& phase_rad,
                                      std::vector<double>& values, int bins) {
    if (bins < 1) throw std::invalid_argument("removePhaseLocked: bins must be >= 1");
    if (phase_rad.size() != values.size())
        throw std::invalid_argument("removePhaseLocked: phase and values differ in length");
    auto bin = [&](double mu) {
        const double w = math::wrapAngle(mu);  // (-pi, pi]
        return std::min(bins - 1, static_cast<int>((w + M_PI) / (2.0 * M_PI) * bins));
    };
    std::vector<double> sum(static_cast<std::size_t>(bins), 0.0), mean(sum.size(), 0.0);
    std::vector<std::size_t> count(sum.size(), 0);
    for (std::size_t k = 0; k < values.size(); ++k) {
        const auto b = static_cast<std::size_t>(bin(phase_rad[k]));
        sum[b] += values[k];
        ++count[b];
    }
    for (std::size_t b = 0; b < sum.size(); ++b)
        mean[b] = count[b] ? sum[b] / static_cast<double>(count[b]) : 0.0;
    for (std::size_t k = 0; k < values.size(); ++k)
        values[k] -= mean[static_cast<std::size_t>(bin(phase_rad[k]))];
    return mean;
}

TuneResult fitAndTune(const std::vector<double>& t_in, const std::vector<double>& u_in,
                      const std::vector<double>& d_in, const TuneOptions& opt,
                      const std::vector<double>& phase_in) {
    if (t_in.size() != u_in.size() || t_in.size() != d_in.size())
        throw std::invalid_argument("fitAndTune: t, u and d must have the same length");
    if (!phase_in.empty() && phase_in.size() != t_in.size())
        throw std::invalid_argument("fitAndTune: the phase column must have one value per sample");
    TuneResult res;
    std::vector<double> t, u, d, phase;
    for (std::size_t k = 0; k < t_in.size(); ++k) {
        const bool phase_ok = phase_in.empty() || std::isfinite(phase_in[k]);
        if (!std::isfinite(t_in[k]) || !std::isfinite(u_in[k]) || !std::isfinite(d_in[k]) ||
            !phase_ok) {
            ++res.dropped_rows;
            continue;
        }
        t.push_back(t_in[k]);
        u.push_back(u_in[k]);
        d.push_back(d_in[k]);
        if (!phase_in.empty()) phase.push_back(phase_in[k]);
    }
    if (t.size() < 50) {
        throw std::invalid_argument("fitAndTune: only " + std::to_string(t.size()) +
                                    " usable samples (need >= 50); check the column names and "
                                    "that the log covers the excitation run");
    }
    std::vector<double> steps;
    for (std::size_t k = 1; k < t.size(); ++k) {
        if (!(t[k] > t[k - 1])) {
            throw std::invalid_argument("fitAndTune: time not strictly increasing at sample " +
                                        std::to_string(k) + "; wrong time column or time scale?");
        }
        steps.push_back(t[k] - t[k - 1]);
    }
    std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2),
                     steps.end());
    const double dt = opt.dt_s > 0.0 ? opt.dt_s : steps[steps.size() / 2];
    const double t0 = t.front() + std::max(opt.begin_s, 0.0);
    const double t1 = std::min(t.back(), t.front() + opt.end_s);
    if (!(t1 > t0)) throw std::invalid_argument("fitAndTune: empty analysis window");
    const std::size_t n = static_cast<std::size_t>(std::floor((t1 - t0) / dt)) + 1;
    if (!phase.empty()) {  // phase-locked part of d over the analysis window only
        std::vector<double> ph_w, d_w;
        std::vector<std::size_t> idx;
        for (std::size_t k = 0; k < t.size(); ++k) {
            if (t[k] < t0 || t[k] > t1) continue;
            idx.push_back(k);
            ph_w.push_back(phase[k]);
            d_w.push_back(d[k]);
        }
        res.phase_locked_rms = rms(d_w);
        removePhaseLocked(ph_w, d_w, opt.phase_bins);
        for (std::size_t j = 0; j < idx.size(); ++j) d[idx[j]] = d_w[j];
        res.phase_removed = true;
        res.residual_rms = rms(d_w);
    }
    const std::vector<double> ur = math::resampleUniform(t, u, t0, dt, n);
    const std::vector<double> dr = math::resampleUniform(t, d, t0, dt, n);
    res.samples = n;
    res.dt_s = dt;

    math::SysidOptions so;
    so.output_error_iterations = opt.output_error_iterations;
    so.skip_samples = static_cast<std::size_t>(std::max(opt.skip_s, 0.0) / dt);
    res.fit = math::fitSecondOrder(ur, dr, dt, so);
    if (!res.fit.has_continuous) {
        throw std::runtime_error("fitAndTune: " + res.fit.continuous_error +
                                 " (discrete fit % = " + std::to_string(res.fit.fit_percent) + ")");
    }

    // Bryson maxima from the simulated response of the fitted model to the recorded input.
    Eigen::VectorXd x_max(2);
    double u_max = 0.0;
    {
        const math::StateSpace dm = math::discretizeZoh(res.fit.continuous_model, dt);
        Eigen::MatrixXd U(static_cast<Eigen::Index>(n - so.skip_samples), 1);
        for (Eigen::Index k = 0; k < U.rows(); ++k) {
            U(k, 0) = ur[so.skip_samples + static_cast<std::size_t>(k)] - res.fit.u_mean;
            u_max = std::max(u_max, std::abs(U(k, 0)));
        }
        Eigen::MatrixXd X;
        math::simulateDiscrete(dm, U, Eigen::VectorXd(), &X);
        x_max = X.cwiseAbs().colwise().maxCoeff().transpose() * opt.x_max_scale;
        u_max *= opt.u_max_scale;
    }
    if (!opt.x_max.empty()) {
        if (opt.x_max.size() != 2) throw std::invalid_argument("fitAndTune: x_max needs 2 values");
        x_max = Eigen::Vector2d(opt.x_max[0], opt.x_max[1]);
    }
    if (opt.u_max > 0.0) u_max = opt.u_max;
    res.tuning = tuneModel(res.fit.continuous_model, x_max, u_max);
    return res;
}

TuneResult fitAndTune(const CsvTable& table, const TuneOptions& opt) {
    const auto& tc = table.column(opt.time_column);
    double scale = opt.time_scale;
    if (!(scale > 0.0)) {
        const std::string& n = opt.time_column;
        scale = (n.size() >= 5 && n.compare(n.size() - 5, 5, "utime") == 0) ? 1e-6 : 1.0;
    }
    std::vector<double> t(tc.size());
    for (std::size_t k = 0; k < tc.size(); ++k) t[k] = tc[k] * scale;
    const std::vector<double> none;
    return fitAndTune(t, table.column(opt.input_column), table.column(opt.output_column), opt,
                      opt.phase_column.empty() ? none : table.column(opt.phase_column));
}

std::string formatTuning(const LqrTuning& t) {
    std::ostringstream s;
    s << std::setprecision(6);
    const math::SecondOrderTf tf = math::transferFunction2(t.model);
    s << "Model (eq. 18), x' = A x + B u, y = C x (observable canonical form, x1 = y = d):\n"
      << "  A =\n"
      << fmtMatrix(t.model.A, "    ") << "  B =\n"
      << fmtMatrix(t.model.B, "    ") << "  C =\n"
      << fmtMatrix(t.model.C, "    ") << "  G(s) = (" << tf.b1 << " s + " << tf.b0 << ") / (s^2 + "
      << tf.a1 << " s + " << tf.a0 << "),  DC gain " << math::dcGain(t.model)(0, 0) << "\n"
      << "  poles: " << fmtPoles(t.open_loop_poles) << "\n"
      << "Bryson's rule (eq. 23): x_max = [" << t.x_max.transpose() << "], u_max = " << t.u_max
      << "\n  Q = diag(" << t.Q.diagonal().transpose() << "), R = " << t.R(0, 0) << "\n"
      << "LQR: K = [" << t.lqr.K << "]  (u = -K x), Riccati residual " << t.lqr.residual << "\n"
      << "  closed-loop poles: " << fmtPoles(t.lqr.closed_loop_poles) << "\n"
      << "PD gains (eq. 24), u = -Kp d - Kd d':\n"
      << "  Kp = " << t.pd.kp << "\n  Kd = " << t.pd.kd << " s\n"
      << "  closed-loop poles with these PD gains: " << fmtPoles(t.pd_closed_loop_poles) << "\n"
      << "As gait gains (if u is the gait's corrective activation, u_a = g_P e_P + g_D e_D):\n"
      << "  g_P = " << -t.pd.kp << ", g_D = " << -t.pd.kd << " s\n";
    // eq. (22) divides by 1 + Kd C B: when it is <= 0, or Kp has the destabilising sign at DC, the
    // PD law reproduces K only through the instantaneous u -> d' feedthrough (C B != 0), which a
    // filtered, delayed derivative does not have. Such gains need a different Q / R.
    const double cb = (t.model.C * t.model.B)(0, 0);
    const double loop = 1.0 + t.pd.kd * cb;
    const double dc = math::dcGain(t.model)(0, 0);
    if (loop <= 0.0 || t.pd.kp * dc < 0.0) {
        s << "WARNING: 1 + Kd C B = " << loop << ", Kp * DC gain = " << t.pd.kp * dc
          << ": these PD gains realise the LQR gain only through the direct u -> d' coupling and "
             "feed d back with the destabilising sign; increase R (--u-scale < 1) or lower the "
             "weight of the second state (--x-max) before using them.\n";
    }
    return s.str();
}

std::string formatReport(const TuneResult& r) {
    std::ostringstream s;
    s << std::setprecision(6);
    s << "Data: " << r.samples << " samples at dt = " << r.dt_s << " s";
    if (r.dropped_rows) s << " (" << r.dropped_rows << " rows with missing values dropped)";
    if (r.phase_removed)
        s << "\nGait limit cycle removed from d (mean per phase bin): rms " << r.phase_locked_rms
          << " -> " << r.residual_rms;
    s << "\nFit: " << r.fit.fit_percent << " % (simulation), rms error " << r.fit.rms_error << ", "
      << r.fit.iterations << " output-error iterations; means removed u " << r.fit.u_mean << ", d "
      << r.fit.y_mean << "\n"
      << "  discrete: d[k] = " << -r.fit.discrete.a1 << " d[k-1] + " << -r.fit.discrete.a2
      << " d[k-2] + " << r.fit.discrete.b1 << " u[k-1] + " << r.fit.discrete.b2 << " u[k-2]\n";
    s << formatTuning(r.tuning);
    return s.str();
}

}  // namespace stride::tune
