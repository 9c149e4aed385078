// LQR-based tuning of the transient sagittal response (fused-angle paper §VI): from logged
// (t, u, d) with u the multi-frequency corrective action activation and d = d_theta, fit the
// second-order model of eq. (18), choose Q and R by Bryson's rule (eq. 23) from the simulated
// response of the model to the data, solve the LQR problem and convert the gains to PD gains by
// eq. (24).
//
// Signs: the PD law is the paper's u = -Kp d - Kd d' in the units and sign of the u column. If u is
// the gait's corrective activation (positive = tilts the robot back, feedback_types.hpp), the
// model's DC gain is negative and the gait gains are g_P = -Kp, g_D = -Kd (u_a = g_P e_P + g_D
// e_D).
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

#include "stride/math/lqr.hpp"
#include "stride/math/sysid.hpp"
#include "stride/tune/csv.hpp"

namespace stride::tune {

struct TuneOptions {
    std::string time_column = "t";
    std::string input_column = "u";
    std::string output_column = "d";
    /// Seconds per time unit; 0 = automatic (1e-6 if the time column name ends in "utime").
    double time_scale = 0.0;
    double dt_s = 0.0;     ///< resampling period; 0 = median sample spacing of the data
    double begin_s = 0.0;  ///< analysis window, seconds after the first sample
    double end_s = std::numeric_limits<double>::infinity();
    double skip_s = 0.5;  ///< initial part of the window left out of the fit (transients)
    int output_error_iterations = 30;
    /// Bryson maxima: from the model's simulated response to the data, times these scales, unless
    /// given explicitly (x_max: one per state, u_max > 0).
    double x_max_scale = 1.0;
    double u_max_scale = 1.0;
    std::vector<double> x_max;
    double u_max = 0.0;
    /// Gait phase column (rad): if set, the phase-locked part of d (its mean over each of
    /// phase_bins bins of the gait cycle) is removed before the fit. The gait's own limit cycle
    /// oscillation is not a response to u and would otherwise be fitted as a resonance at the
    /// gait frequency; the excitation avoids that frequency and its harmonics.
    std::string phase_column;
    int phase_bins = 36;
};

/// LQR and PD part on a given continuous 2-state SISO model.
struct LqrTuning {
    math::StateSpace model;
    Eigen::VectorXcd open_loop_poles;
    Eigen::VectorXd x_max;
    double u_max = 0.0;
    Eigen::MatrixXd Q, R;
    math::CareSolution lqr;
    math::PdGains pd;                       ///< u = -kp d - kd d'
    Eigen::VectorXcd pd_closed_loop_poles;  ///< eig(A - B K(pd)), equal to lqr's by construction
};

struct TuneResult {
    std::size_t samples = 0;  ///< after resampling and windowing
    double dt_s = 0.0;
    std::size_t dropped_rows = 0;                       ///< rows with NaN in the selected columns
    bool phase_removed = false;                         ///< the phase-locked part of d was removed
    double phase_locked_rms = 0.0, residual_rms = 0.0;  ///< rms of d before / after the removal
    math::SecondOrderFit fit;
    LqrTuning tuning;
};

/// Subtracts from `values` their mean over each of `bins` equal bins of the phase in (-pi, pi]
/// (any phase is wrapped); returns the bin means. Bins without samples have mean 0. Throws
/// std::invalid_argument for bins < 1 or sizes that differ.
std::vector<double> removePhaseLocked(const std::vector<double>& phase_rad,
                                      std::vector<double>& values, int bins);

/// Throws std::invalid_argument / std::runtime_error with a message naming the problem (too few
/// samples, non-increasing time, a fit without continuous equivalent, ...).
LqrTuning tuneModel(const math::StateSpace& model, const Eigen::VectorXd& x_max, double u_max);
/// `phase` may be empty (no phase-locked removal) or one gait phase per sample.
TuneResult fitAndTune(const std::vector<double>& t_s, const std::vector<double>& u,
                      const std::vector<double>& d, const TuneOptions& opt,
                      const std::vector<double>& phase = {});
TuneResult fitAndTune(const CsvTable& table, const TuneOptions& opt);

/// Human-readable report: model, poles, fit quality, Q, R, K, closed-loop poles, PD gains.
std::string formatReport(const TuneResult& r);
std::string formatTuning(const LqrTuning& t);

}  // namespace stride::tune
