// System identification for the LQR tuning of fused-angle paper §VI: multi-frequency excitation
// signal, and least-squares fit of a second-order SISO model from sampled (u, y) data (the paper
// used MATLAB's System Identification Toolbox; this is a self-contained equivalent).
#pragma once

#include <string>
#include <vector>

#include "stride/math/state_space.hpp"

namespace stride::math {

// -------------------------------------------------------------------------------- excitation

/// Sum-of-sines excitation u(t) = offset + ramp(t) * s * sum_k sin(2 pi f_k t + phi_k), with
/// Schroeder phases phi_k = -pi k (k - 1) / K (low crest factor for equal amplitudes) and s chosen
/// so the peak of the sum over one period equals peak_amplitude. Frequencies are integer multiples
/// of base_frequency_hz, so the signal is periodic with period 1 / base_frequency_hz; avoid the
/// gait frequency and its harmonics (they are in the measured response anyway).
struct MultisineParams {
    /// Explicit frequencies (Hz), each rounded to a multiple of base_frequency_hz. If empty,
    /// `count` harmonics log-spaced between min_frequency_hz and max_frequency_hz are used.
    std::vector<double> frequencies_hz;
    double base_frequency_hz = 0.1;  ///< fundamental; the period is 1 / base_frequency_hz
    double min_frequency_hz = 0.2;
    double max_frequency_hz = 10.0;
    int count = 12;
    double peak_amplitude = 1.0;  ///< peak |u - offset| over a period (after the ramp)
    double offset = 0.0;
    double ramp_in_s =
        1.0;  ///< smooth (C1) fade-in from 0 so the signal does not start with a jump

    template <class V>
    void describe(V& v) {
        v.list("frequencies_hz", frequencies_hz, {1e-3, 100.0}, "Hz",
               "explicit frequencies (empty: count log-spaced harmonics)");
        v.param("base_frequency_hz", base_frequency_hz, {1e-3, 100.0}, "Hz",
                "fundamental: the period is its inverse");
        v.param("min_frequency_hz", min_frequency_hz, {1e-3, 100.0}, "Hz", "lowest harmonic");
        v.param("max_frequency_hz", max_frequency_hz, {1e-3, 100.0}, "Hz", "highest harmonic");
        v.param("count", count, {1, 200}, "1", "number of log-spaced harmonics");
        v.param("peak_amplitude", peak_amplitude, {0.0, 1.0}, "1", "peak |u - offset|");
        v.param("offset", offset, {-1.0, 1.0}, "1", "constant added to u");
        v.param("ramp_in_s", ramp_in_s, {0.0, 60.0}, "s", "C1 fade-in from 0");
    }
};

class MultisineExcitation {
  public:
    /// Throws std::invalid_argument for non-positive base frequency, empty frequency set,
    /// min > max, or negative amplitude.
    explicit MultisineExcitation(const MultisineParams& p = {});

    double value(double t_s) const;
    const std::vector<double>& frequenciesHz() const { return freqs_; }
    double periodS() const { return 1.0 / base_hz_; }

  private:
    std::vector<double> freqs_, phases_;
    double base_hz_ = 0.1, scale_ = 1.0, offset_ = 0.0, ramp_s_ = 0.0;
};

// ------------------------------------------------------------------------------- model fitting

/// Discrete second-order model with delay one sample (no feedthrough, as ZOH sampling of a
/// continuous model with D = 0 gives):
///   y[k] + a1 y[k-1] + a2 y[k-2] = b1 u[k-1] + b2 u[k-2].
struct DiscreteArx2 {
    double a1 = 0.0, a2 = 0.0, b1 = 0.0, b2 = 0.0;
};

struct SysidOptions {
    /// Steiglitz-McBride iterations refining the equation-error (ARX) estimate to an output-error
    /// estimate, which is unbiased under output noise uncorrelated with u. 0: plain ARX.
    int output_error_iterations = 30;
    bool remove_means = true;      ///< fit deviations from the means of u and y
    std::size_t skip_samples = 0;  ///< initial samples left out of the fit (transients)
};

struct SecondOrderFit {
    DiscreteArx2 discrete;
    StateSpace discrete_model;  ///< observable canonical discrete realisation, y = x1
    /// ZOH-equivalent continuous model (eq. 18) in observable canonical form (x1 = y), D = 0.
    /// Empty (and continuous_error set) if the discrete model has no real continuous equivalent.
    StateSpace continuous_model;
    bool has_continuous = false;
    std::string continuous_error;
    double dt_s = 0.0;
    double u_mean = 0.0, y_mean = 0.0;  ///< removed before fitting (0 unless remove_means)
    /// 100 (1 - |y - y_sim| / |y - mean y|): simulation fit of the model to the data, percent.
    double fit_percent = 0.0;
    double rms_error = 0.0;  ///< rms of y - y_sim
    int iterations = 0;
};

/// Fits a second-order model to uniformly sampled u[k], y[k] (period dt_s). Throws
/// std::invalid_argument for mismatched lengths, fewer than 20 usable samples, dt_s <= 0 or
/// non-finite data and std::runtime_error if the data does not excite the model (singular normal
/// equations: e.g. constant input). A discrete pole on the negative real axis (no continuous
/// equivalent; typical of plain ARX on very noisy data) leaves has_continuous false.
SecondOrderFit fitSecondOrder(const std::vector<double>& u, const std::vector<double>& y,
                              double dt_s, const SysidOptions& options = {});

/// Output of the ARX model driven by u from zero initial conditions.
std::vector<double> simulateArx2(const DiscreteArx2& m, const std::vector<double>& u);

/// Linear-interpolation resampling of (t, x) onto a uniform grid t0, t0 + dt, ... <= t_end; t must
/// be strictly increasing. Used to prepare logged data with timing jitter for fitSecondOrder.
std::vector<double> resampleUniform(const std::vector<double>& t, const std::vector<double>& x,
                                    double t0, double dt_s, std::size_t n);

}  // namespace stride::math
