#include "stride/math/sysid.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace stride::math {

// -------------------------------------------------------------------------------- excitation

MultisineExcitation::MultisineExcitation(const MultisineParams& p) {
    if (!(p.base_frequency_hz > 0.0) || !std::isfinite(p.base_frequency_hz)) {
        throw std::invalid_argument("MultisineExcitation: base_frequency_hz must be > 0, got " +
                                    std::to_string(p.base_frequency_hz));
    }
    if (!(p.peak_amplitude >= 0.0))
        throw std::invalid_argument("MultisineExcitation: peak_amplitude must be >= 0");
    base_hz_ = p.base_frequency_hz;
    offset_ = p.offset;
    ramp_s_ = std::max(p.ramp_in_s, 0.0);
    std::vector<long> harmonics;
    if (!p.frequencies_hz.empty()) {
        for (double f : p.frequencies_hz) {
            if (!(f > 0.0) || !std::isfinite(f))
                throw std::invalid_argument("MultisineExcitation: frequencies must be > 0 Hz");
            harmonics.push_back(std::max(1L, std::lround(f / base_hz_)));
        }
    } else {
        if (!(p.min_frequency_hz > 0.0) || p.max_frequency_hz < p.min_frequency_hz || p.count < 1) {
            throw std::invalid_argument(
                "MultisineExcitation: need 0 < min_frequency_hz <= max_frequency_hz and count >= 1 "
                "(got " +
                std::to_string(p.min_frequency_hz) + ", " + std::to_string(p.max_frequency_hz) +
                ", " + std::to_string(p.count) + ")");
        }
        const double lo = std::log(p.min_frequency_hz), hi = std::log(p.max_frequency_hz);
        for (int k = 0; k < p.count; ++k) {
            const double f =
                std::exp(p.count == 1 ? lo : lo + (hi - lo) * k / static_cast<double>(p.count - 1));
            harmonics.push_back(std::max(1L, std::lround(f / base_hz_)));
        }
    }
    std::sort(harmonics.begin(), harmonics.end());
    // Coinciding harmonics (dense log spacing at low frequency) are moved up to stay distinct.
    for (std::size_t i = 1; i < harmonics.size(); ++i)
        if (harmonics[i] <= harmonics[i - 1]) harmonics[i] = harmonics[i - 1] + 1;
    const double K = static_cast<double>(harmonics.size());
    for (std::size_t k = 0; k < harmonics.size(); ++k) {
        freqs_.push_back(static_cast<double>(harmonics[k]) * base_hz_);
        const double kk = static_cast<double>(k + 1);
        phases_.push_back(-std::numbers::pi * kk * (kk - 1.0) / K);  // Schroeder phases
    }
    // Peak of the unscaled sum over one period, sampled finely enough for the highest harmonic.
    const double period = 1.0 / base_hz_;
    const std::size_t samples =
        std::max<std::size_t>(2000, static_cast<std::size_t>(40.0 * freqs_.back() * period));
    double peak = 0.0;
    for (std::size_t i = 0; i < samples; ++i) {
        const double t = period * static_cast<double>(i) / static_cast<double>(samples);
        double s = 0.0;
        for (std::size_t k = 0; k < freqs_.size(); ++k)
            s += std::sin(2.0 * std::numbers::pi * freqs_[k] * t + phases_[k]);
        peak = std::max(peak, std::fabs(s));
    }
    scale_ = peak > 0.0 ? p.peak_amplitude / peak : 0.0;
}

double MultisineExcitation::value(double t) const {
    if (t < 0.0) return offset_;
    double s = 0.0;
    for (std::size_t k = 0; k < freqs_.size(); ++k)
        s += std::sin(2.0 * std::numbers::pi * freqs_[k] * t + phases_[k]);
    double ramp = 1.0;
    if (ramp_s_ > 0.0 && t < ramp_s_) {
        const double x = t / ramp_s_;
        ramp = x * x * (3.0 - 2.0 * x);
    }
    return offset_ + ramp * scale_ * s;
}

// ------------------------------------------------------------------------------- model fitting

namespace {

struct LsResult {
    DiscreteArx2 m;
    bool ok = false;
};

// Equation-error least squares on (u, y): y[k] = -a1 y[k-1] - a2 y[k-2] + b1 u[k-1] + b2 u[k-2].
LsResult arxLeastSquares(const std::vector<double>& u, const std::vector<double>& y) {
    const std::size_t n = y.size();
    const Eigen::Index rows = static_cast<Eigen::Index>(n - 2);
    Eigen::MatrixXd Phi(rows, 4);
    Eigen::VectorXd Y(rows);
    for (std::size_t k = 2; k < n; ++k) {
        const Eigen::Index r = static_cast<Eigen::Index>(k - 2);
        Phi(r, 0) = -y[k - 1];
        Phi(r, 1) = -y[k - 2];
        Phi(r, 2) = u[k - 1];
        Phi(r, 3) = u[k - 2];
        Y(r) = y[k];
    }
    // Column scaling keeps the QR rank decision independent of the units of u and y.
    Eigen::Vector4d scale;
    for (int c = 0; c < 4; ++c) {
        const double nc = Phi.col(c).norm();
        scale(c) = nc > 0.0 ? nc : 1.0;
        Phi.col(c) /= scale(c);
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Phi);
    qr.setThreshold(1e-10);
    LsResult res;
    if (qr.rank() < 4) return res;
    const Eigen::Vector4d th = qr.solve(Y).cwiseQuotient(scale);
    res.m = {th(0), th(1), th(2), th(3)};
    res.ok = th.allFinite();
    return res;
}

// Reflects poles of z^2 + a1 z + a2 outside the unit circle to the inside (for prefiltering).
void stabilise(double& a1, double& a2) {
    const std::complex<double> disc = std::sqrt(std::complex<double>(a1 * a1 - 4.0 * a2, 0.0));
    std::complex<double> p1 = (-a1 + disc) / 2.0, p2 = (-a1 - disc) / 2.0;
    auto refl = [](std::complex<double> p) {
        double r = std::abs(p);
        if (r > 1.0) {
            p /= r * r;  // 1 / conj(p): same angle, magnitude 1 / r
            r = 1.0 / r;
        }
        return r > 0.999 ? p * (0.999 / r) : p;  // strictly inside so the prefilter is stable
    };
    p1 = refl(p1);
    p2 = refl(p2);
    a1 = -(p1 + p2).real();
    a2 = (p1 * p2).real();
}

double fitPercent(const std::vector<double>& y, const std::vector<double>& ys, double* rms) {
    double e2 = 0.0, m = 0.0;
    for (double v : y) m += v;
    m /= static_cast<double>(y.size());
    double d2 = 0.0;
    for (std::size_t k = 0; k < y.size(); ++k) {
        e2 += (y[k] - ys[k]) * (y[k] - ys[k]);
        d2 += (y[k] - m) * (y[k] - m);
    }
    if (rms) *rms = std::sqrt(e2 / static_cast<double>(y.size()));
    if (!(d2 > 0.0)) return 0.0;
    return 100.0 * (1.0 - std::sqrt(e2 / d2));
}

}  // namespace

std::vector<double> simulateArx2(const DiscreteArx2& m, const std::vector<double>& u) {
    std::vector<double> y(u.size(), 0.0);
    for (std::size_t k = 0; k < u.size(); ++k) {
        double v = 0.0;
        if (k >= 1) v += -m.a1 * y[k - 1] + m.b1 * u[k - 1];
        if (k >= 2) v += -m.a2 * y[k - 2] + m.b2 * u[k - 2];
        y[k] = v;
    }
    return y;
}

SecondOrderFit fitSecondOrder(const std::vector<double>& u_in, const std::vector<double>& y_in,
                              double dt_s, const SysidOptions& opt) {
    if (u_in.size() != y_in.size()) {
        throw std::invalid_argument("fitSecondOrder: u has " + std::to_string(u_in.size()) +
                                    " samples but y has " + std::to_string(y_in.size()));
    }
    if (!(dt_s > 0.0) || !std::isfinite(dt_s))
        throw std::invalid_argument("fitSecondOrder: dt_s must be > 0, got " +
                                    std::to_string(dt_s));
    if (u_in.size() < opt.skip_samples + 20) {
        throw std::invalid_argument("fitSecondOrder: need at least 20 samples after skipping " +
                                    std::to_string(opt.skip_samples) + ", got " +
                                    std::to_string(u_in.size()));
    }
    std::vector<double> u(u_in.begin() + static_cast<long>(opt.skip_samples), u_in.end());
    std::vector<double> y(y_in.begin() + static_cast<long>(opt.skip_samples), y_in.end());
    SecondOrderFit fit;
    fit.dt_s = dt_s;
    for (std::size_t k = 0; k < u.size(); ++k) {
        if (!std::isfinite(u[k]) || !std::isfinite(y[k])) {
            throw std::invalid_argument("fitSecondOrder: non-finite sample at index " +
                                        std::to_string(k + opt.skip_samples));
        }
        fit.u_mean += u[k];
        fit.y_mean += y[k];
    }
    if (opt.remove_means) {
        fit.u_mean /= static_cast<double>(u.size());
        fit.y_mean /= static_cast<double>(y.size());
        for (std::size_t k = 0; k < u.size(); ++k) {
            u[k] -= fit.u_mean;
            y[k] -= fit.y_mean;
        }
    } else {
        fit.u_mean = fit.y_mean = 0.0;
    }

    LsResult ls = arxLeastSquares(u, y);
    if (!ls.ok) {
        throw std::runtime_error(
            "fitSecondOrder: the data does not determine a second-order model (rank-deficient "
            "regression); excite with a multi-frequency input and check the u and d columns");
    }
    DiscreteArx2 best = ls.m;
    double best_fit = fitPercent(y, simulateArx2(best, u), nullptr);
    DiscreteArx2 cur = ls.m;
    int iters = 0;
    // Steiglitz-McBride: prefilter u and y by 1 / A(q) of the current estimate and re-solve; the
    // fixed point minimises the output error for white measurement noise.
    std::vector<double> uf(u.size()), yf(y.size());
    for (int it = 0; it < opt.output_error_iterations; ++it) {
        double a1 = cur.a1, a2 = cur.a2;
        stabilise(a1, a2);
        for (std::size_t k = 0; k < u.size(); ++k) {
            double fu = u[k], fy = y[k];
            if (k >= 1) {
                fu -= a1 * uf[k - 1];
                fy -= a1 * yf[k - 1];
            }
            if (k >= 2) {
                fu -= a2 * uf[k - 2];
                fy -= a2 * yf[k - 2];
            }
            uf[k] = fu;
            yf[k] = fy;
        }
        const LsResult next = arxLeastSquares(uf, yf);
        if (!next.ok) break;
        const double change = std::fabs(next.m.a1 - cur.a1) + std::fabs(next.m.a2 - cur.a2) +
                              std::fabs(next.m.b1 - cur.b1) + std::fabs(next.m.b2 - cur.b2);
        const double size =
            std::fabs(cur.a1) + std::fabs(cur.a2) + std::fabs(cur.b1) + std::fabs(cur.b2);
        cur = next.m;
        iters = it + 1;
        const double f = fitPercent(y, simulateArx2(cur, u), nullptr);
        if (f > best_fit) {
            best_fit = f;
            best = cur;
        }
        if (change <= 1e-10 * (1.0 + size)) break;
    }
    fit.discrete = best;
    fit.iterations = iters;
    fit.fit_percent = fitPercent(y, simulateArx2(best, u), &fit.rms_error);

    Eigen::Matrix2d Ad;
    Ad << -best.a1, 1.0, -best.a2, 0.0;
    fit.discrete_model.A = Ad;
    fit.discrete_model.B = Eigen::Vector2d(best.b1, best.b2);
    fit.discrete_model.C = Eigen::RowVector2d(1.0, 0.0);
    fit.discrete_model.D = Eigen::MatrixXd::Zero(1, 1);
    fit.discrete_model.dt_s = dt_s;
    try {
        const StateSpace c = continuousFromZoh(fit.discrete_model);
        SecondOrderTf tf = transferFunction2(c);
        tf.d = 0.0;
        fit.continuous_model = observableCanonical(tf);
        fit.has_continuous = true;
    } catch (const std::domain_error& e) {
        fit.continuous_error = e.what();
    }
    return fit;
}

std::vector<double> resampleUniform(const std::vector<double>& t, const std::vector<double>& x,
                                    double t0, double dt_s, std::size_t n) {
    if (t.size() != x.size() || t.size() < 2)
        throw std::invalid_argument("resampleUniform: need >= 2 samples and t, x of equal length");
    if (!(dt_s > 0.0)) throw std::invalid_argument("resampleUniform: dt_s must be > 0");
    for (std::size_t i = 1; i < t.size(); ++i) {
        if (!(t[i] > t[i - 1])) {
            throw std::invalid_argument("resampleUniform: time not strictly increasing at index " +
                                        std::to_string(i) + " (" + std::to_string(t[i - 1]) +
                                        " then " + std::to_string(t[i]) + ")");
        }
    }
    std::vector<double> out(n);
    std::size_t j = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double tk = t0 + dt_s * static_cast<double>(k);
        while (j + 2 < t.size() && t[j + 1] < tk) ++j;
        const double s = (tk - t[j]) / (t[j + 1] - t[j]);
        out[k] = x[j] + std::clamp(s, 0.0, 1.0) * (x[j + 1] - x[j]);
    }
    return out;
}

}  // namespace stride::math
