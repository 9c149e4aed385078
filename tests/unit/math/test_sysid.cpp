#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

#include "stride/math/lqr.hpp"
#include "stride/math/sysid.hpp"

using namespace stride::math;

namespace {

std::vector<double> sortedPoleMagnitudes(const StateSpace& m) {
    const Eigen::VectorXcd p = poles(m);
    std::vector<double> v;
    for (Eigen::Index i = 0; i < p.size(); ++i) v.push_back(std::abs(p(i)));
    std::sort(v.begin(), v.end());
    return v;
}

// Relative frequency response error max_w |G_fit(jw) - G_true(jw)| / |G_true(jw)| over the band
// the excitation covers.
double maxResponseError(const StateSpace& fit, const StateSpace& truth) {
    auto G = [](const StateSpace& m, double w) {
        const Eigen::MatrixXcd sI =
            std::complex<double>(0.0, w) * Eigen::MatrixXcd::Identity(m.states(), m.states()) -
            m.A.cast<std::complex<double>>();
        return (m.C.cast<std::complex<double>>() * sI.inverse() * m.B.cast<std::complex<double>>())(
            0, 0);
    };
    double e = 0.0;
    for (double w : {1.0, 3.0, 10.0, 16.0, 30.0, 60.0, 100.0, 236.0}) {
        e = std::max(e, std::abs(G(fit, w) - G(truth, w)) / std::abs(G(truth, w)));
    }
    return e;
}

struct Data {
    std::vector<double> u, y;
};

// Paper model (eq. 19-20) sampled at dt, driven by a multisine, with white output noise of
// relative level `noise` (fraction of the noise-free output rms).
Data simulatePaperModel(double dt, double duration, double noise, unsigned seed) {
    MultisineParams mp;
    mp.base_frequency_hz = 0.1;
    mp.min_frequency_hz = 0.3;
    mp.max_frequency_hz = 40.0;
    mp.count = 24;
    mp.peak_amplitude = 0.2;
    mp.ramp_in_s = 0.5;
    const MultisineExcitation ex(mp);
    const StateSpace d = discretizeZoh(paperSagittalModel(), dt);
    const std::size_t n = static_cast<std::size_t>(duration / dt);
    Eigen::MatrixXd U(n, 1);
    for (std::size_t k = 0; k < n; ++k) U(k, 0) = ex.value(dt * k);
    const Eigen::MatrixXd Y = simulateDiscrete(d, U);
    const double rms = std::sqrt(Y.squaredNorm() / n);
    std::mt19937 rng(seed);
    std::normal_distribution<double> nd(0.0, noise * rms);
    Data out;
    for (std::size_t k = 0; k < n; ++k) {
        out.u.push_back(U(k, 0));
        out.y.push_back(Y(k, 0) + nd(rng));
    }
    return out;
}

}  // namespace

TEST(Multisine, PeakPeriodicityAndRamp) {
    MultisineParams p;
    p.base_frequency_hz = 0.2;
    p.min_frequency_hz = 0.2;
    p.max_frequency_hz = 8.0;
    p.count = 10;
    p.peak_amplitude = 0.3;
    p.offset = 0.05;
    p.ramp_in_s = 1.0;
    const MultisineExcitation ex(p);
    EXPECT_EQ(ex.frequenciesHz().size(), 10u);
    for (std::size_t i = 1; i < ex.frequenciesHz().size(); ++i) {
        EXPECT_GT(ex.frequenciesHz()[i], ex.frequenciesHz()[i - 1]);
        const double h = ex.frequenciesHz()[i] / 0.2;
        EXPECT_NEAR(h, std::round(h), 1e-9);  // harmonics of the base frequency
    }
    EXPECT_DOUBLE_EQ(ex.value(0.0), 0.05);
    double peak = 0.0;
    for (double t = 5.0; t < 10.0; t += 1e-4) peak = std::max(peak, std::fabs(ex.value(t) - 0.05));
    EXPECT_NEAR(peak, 0.3, 0.003);
    EXPECT_NEAR(ex.value(7.3), ex.value(7.3 + ex.periodS()), 1e-9);
    EXPECT_THROW(MultisineExcitation({.frequencies_hz = {}, .base_frequency_hz = 0.0}),
                 std::invalid_argument);
}

TEST(Sysid, RecoversPaperModelFromNoiselessData) {
    const double dt = 0.005;
    const Data d = simulatePaperModel(dt, 30.0, 0.0, 1);
    const SecondOrderFit fit = fitSecondOrder(d.u, d.y, dt);
    ASSERT_TRUE(fit.has_continuous) << fit.continuous_error;
    const auto pm = sortedPoleMagnitudes(fit.continuous_model);
    EXPECT_NEAR(pm[0], 16.77, 0.01);
    EXPECT_NEAR(pm[1], 236.3, 0.1);
    EXPECT_GT(fit.fit_percent, 99.9);
    const SecondOrderTf a = transferFunction2(fit.continuous_model);
    const SecondOrderTf b = transferFunction2(paperSagittalModel());
    EXPECT_NEAR(a.b1, b.b1, 1e-3 * std::abs(b.b1));
    EXPECT_NEAR(a.b0, b.b0, 1e-3 * std::abs(b.b0));
}

TEST(Sysid, RecoversPaperModelFromNoisyDataToAFewPercent) {
    const double dt = 0.005;
    const Data d = simulatePaperModel(dt, 60.0, 0.2, 2);  // 20 % output noise
    const SecondOrderFit fit = fitSecondOrder(d.u, d.y, dt);
    ASSERT_TRUE(fit.has_continuous) << fit.continuous_error;
    const auto pm = sortedPoleMagnitudes(fit.continuous_model);
    // The model has a zero at -19.3 rad/s next to its slow pole (-16.77), so the slow pole alone is
    // weakly identifiable (spread ~10 % over noise seeds at this noise level) while the frequency
    // response, the fast pole and the DC gain are accurate to a few percent.
    EXPECT_LT(maxResponseError(fit.continuous_model, paperSagittalModel()), 0.03);
    EXPECT_NEAR(pm[0], 16.77, 0.15 * 16.77);
    EXPECT_NEAR(pm[1], 236.3, 0.05 * 236.3);
    const double g_fit = dcGain(fit.continuous_model)(0, 0);
    const double g_true = dcGain(paperSagittalModel())(0, 0);
    EXPECT_NEAR(g_fit, g_true, 0.03 * std::abs(g_true));
    const SecondOrderTf a = transferFunction2(fit.continuous_model);
    const SecondOrderTf b = transferFunction2(paperSagittalModel());
    EXPECT_NEAR(a.b1, b.b1, 0.05 * std::abs(b.b1));
    // The PD gains derived through LQR from the fitted model match those from the true model.
    const Eigen::Matrix2d Q = brysonWeights(Eigen::Vector2d(0.05, 0.05));
    const Eigen::MatrixXd R = brysonWeights(Eigen::VectorXd::Constant(1, 0.3));
    const StateSpace truth = observableCanonical(b);
    const PdGains pd_fit = stateFeedbackToPd(
        fit.continuous_model, solveCare(fit.continuous_model.A, fit.continuous_model.B, Q, R).K);
    const PdGains pd_true = stateFeedbackToPd(truth, solveCare(truth.A, truth.B, Q, R).K);
    EXPECT_NEAR(pd_fit.kp, pd_true.kp, 0.05 * std::abs(pd_true.kp));
    EXPECT_NEAR(pd_fit.kd, pd_true.kd, 0.05 * std::abs(pd_true.kd) + 1e-4);
}

TEST(Sysid, OutputErrorIterationsRemoveTheArxNoiseBias) {
    const double dt = 0.005;
    const Data d = simulatePaperModel(dt, 60.0, 0.3, 3);
    SysidOptions arx;
    arx.output_error_iterations = 0;
    const SecondOrderFit f_arx = fitSecondOrder(d.u, d.y, dt, arx);
    const SecondOrderFit f_oe = fitSecondOrder(d.u, d.y, dt);
    ASSERT_TRUE(f_oe.has_continuous) << f_oe.continuous_error;
    const double g_true = dcGain(paperSagittalModel())(0, 0);
    // Plain ARX may even put a discrete pole on the negative real axis (no continuous model), so
    // compare the slow pole in the z-plane: s = -ln|z| / dt.
    auto slowPole = [dt](const DiscreteArx2& m) {
        const std::complex<double> disc = std::sqrt(std::complex<double>(m.a1 * m.a1 - 4 * m.a2));
        const double z = std::max(std::abs((-m.a1 + disc) / 2.0), std::abs((-m.a1 - disc) / 2.0));
        return -std::log(z) / dt;
    };
    const double slow_arx = slowPole(f_arx.discrete);
    const double slow_oe = slowPole(f_oe.discrete);
    EXPECT_LT(std::abs(slow_oe - 16.77), std::abs(slow_arx - 16.77));
    EXPECT_NEAR(dcGain(f_oe.continuous_model)(0, 0), g_true, 0.05 * std::abs(g_true));
    EXPECT_GE(f_oe.fit_percent, f_arx.fit_percent - 1e-9);
}

TEST(Sysid, MeansAreRemovedAndReported) {
    const double dt = 0.005;
    Data d = simulatePaperModel(dt, 20.0, 0.0, 4);
    for (auto& v : d.y) v += 0.03;  // e.g. a residual fused pitch offset
    const SecondOrderFit fit = fitSecondOrder(d.u, d.y, dt);
    EXPECT_NEAR(sortedPoleMagnitudes(fit.continuous_model)[0], 16.77, 0.2);
    EXPECT_GT(fit.y_mean, 0.02);
}

TEST(Sysid, RejectsUnusableData) {
    std::vector<double> u(100, 1.0), y(100, 0.5);
    EXPECT_THROW(fitSecondOrder(u, y, 0.005), std::runtime_error);  // no excitation
    EXPECT_THROW(fitSecondOrder(u, std::vector<double>(99, 0.0), 0.005), std::invalid_argument);
    EXPECT_THROW(fitSecondOrder(std::vector<double>(5, 0.0), std::vector<double>(5, 0.0), 0.005),
                 std::invalid_argument);
    EXPECT_THROW(fitSecondOrder(u, y, 0.0), std::invalid_argument);
}

TEST(Resample, LinearInterpolationOnJitteredTimes) {
    std::vector<double> t, x;
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> j(0.004, 0.006);
    double tt = 0.0;
    for (int k = 0; k < 500; ++k) {
        t.push_back(tt);
        x.push_back(3.0 * tt - 1.0);
        tt += j(rng);
    }
    const auto r = resampleUniform(t, x, 0.0, 0.005, 400);
    for (std::size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(r[k], 3.0 * 0.005 * k - 1.0, 1e-12);
    EXPECT_THROW(resampleUniform({0.0, 0.0}, {1.0, 2.0}, 0.0, 0.1, 2), std::invalid_argument);
}
