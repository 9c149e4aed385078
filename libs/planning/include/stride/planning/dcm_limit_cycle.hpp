// DCM limit cycle: the gait's own, learned deviation of the measured DCM from the LIPM's nominal
// DCM, as a function of the time in the step, one cycle per stance foot. The DCM analogue of the
// fused-angle paper's expected fused angle limit cycles (§V-A): feedback acts on the deviation
// from the expected cycle, not on the raw signal.
//
// Why: the step-timing paper's planner assumes a point-foot LIPM, whose DCM at time t of a step
// on the stance foot (origin) is  xi_nom(t) = xi_T e^{omega0 (t - T)},  xi_T = u_T + b  (eq. 1-5).
// A CPG gait on wide flat feet sways its CoM far less than that (its ZMP moves within the foot),
// so the measured DCM differs from xi_nom by several centimetres every step even undisturbed
// (simulator: 5 cm RMS sagittal, 7 cm lateral) and the planner "corrects" a gait that is fine.
// Learning the mean deviation per phase bin d(s, phi) (exponentially weighted over steps) and
// planning on  xi_nom(t) + (xi_meas - xi_nom(t) - d(s, phi)),  i.e. xi_meas - d, makes the
// undisturbed plan nominal while a push, which the slow average has not absorbed, is answered.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "stride/planning/nominal_step.hpp"

namespace stride::planning {

struct DcmLimitCycleParams {
    bool enabled = true;
    int bins = 20;                 ///< phase bins over the nominal step duration
    double learning_rate = 0.05;   ///< EW weight of a new sample in its bin (per visit)
    int warmup_visits = 20;        ///< samples per bin before the cycle is applied (fades in)
    double max_deviation_m = 0.2;  ///< samples further off (a push, a fall) are not learned

    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled, "plan on the DCM minus the learned deviation from the LIPM's");
        v.param("bins", bins, {1, 1000}, "", "phase bins over the nominal step, per stance foot");
        v.param("learning_rate", learning_rate, {1e-4, 1.0}, "",
                "EW weight of a new sample per visit of its bin (0.05: ~20 steps of memory)");
        v.param("warmup_visits", warmup_visits, {0, 1e6}, "", "samples per bin before applied");
        v.param("max_deviation_m", max_deviation_m, {1e-3, 2.0}, "m",
                "larger deviations (a push) are not learned");
    }
};

void validate(const DcmLimitCycleParams& p);

class DcmLimitCycle {
  public:
    explicit DcmLimitCycle(const DcmLimitCycleParams& params = {});
    /// Learned deviation at the phase fraction s = t / T_nom (clamped to [0, 1)) of a step on
    /// `stance`, weighted by the warm-up (0 before any sample).
    Eigen::Vector2d expected(common::Side stance, double phase_fraction) const;
    /// Adds a measured deviation xi_meas - xi_nom(t) (stance frame).
    void learn(common::Side stance, double phase_fraction, const Eigen::Vector2d& deviation_m);
    void reset();
    const DcmLimitCycleParams& params() const { return params_; }

  private:
    std::size_t bin(common::Side stance, double phase_fraction) const;
    DcmLimitCycleParams params_;
    std::vector<Eigen::Vector2d> mean_;
    std::vector<int> visits_;
};

/// The gait's step-to-step DCM model (issue 19 item 1): the linear gain from the DCM's deviation
/// from its limit cycle at the phase s of a step to that deviation at the touchdown,
///   d(T) = a(s) d(s)   per axis, per phase bin,
/// identified from the walk itself by least squares over the steps (exponentially forgetting
/// sums, like the feedback identification of the fused-angle paper §VI but online). The
/// point-foot LIPM's gain is e^{omega0 (T - t)} (eq. 1-5 of the step-timing paper); on the kid's
/// flat feet the ZMP moves within the foot and absorbs part of a deviation, so the gait's gain
/// is smaller and the LIPM over-corrects an undisturbed walk. The planner plans on the deviation
/// scaled by a(s) / e^{omega0 (T_nom - t)}: the LIPM's prediction of the touchdown DCM becomes
/// the gait's own.
struct DcmStepModelParams {
    bool enabled = true;
    int bins = 10;             ///< phase bins over the nominal step (per axis, both feet)
    double forgetting = 0.02;  ///< EW weight of a new step in the sums (~50 steps of memory)
    // 4 steps (2 s): with 20 the planner answered the gait's own sagittal scatter on the LIPM's
    // gain for the first 10 s of the demo, and the unequal steps turned the robot by 35 deg
    // (landing - nominal x 43 mm RMS over 5-13 s; with 4: 15 mm, 3 deg).
    int warmup_steps = 4;             ///< steps before the fitted gain is applied (fades in)
    double min_excitation_m = 0.005;  ///< RMS deviation per bin below which the gain stays LIPM
    double min_gain_ratio = 0.0;      ///< a(s) / LIPM gain is clamped to [min, max]
    double max_gain_ratio = 1.5;
    double max_deviation_m = 0.2;  ///< larger deviations (a fall) are not used in the fit
    // Absorption limit: the fit sees the undisturbed walk, whose deviations (a few cm) the ZMP
    // absorbs by moving within the sole; a push's deviation is larger than the sole can absorb,
    // and beyond that the DCM diverges at the LIPM's rate. With the limit on, the part of the
    // residual beyond max_absorbed_m (per axis) is planned on at the LIPM's gain, only the part
    // within it at the fitted gain.
    bool absorption_limit_enabled = false;
    double max_absorbed_x_m = 0.03;  ///< sagittal deviation the gait's fitted gain applies to
    double max_absorbed_y_m = 0.03;  ///< lateral deviation the gait's fitted gain applies to

    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled,
               "plan on the gait's fitted step-to-step DCM gain, not the LIPM's");
        v.flag("absorption_limit_enabled", absorption_limit_enabled,
               "the fitted gain only on the residual within max_absorbed_*_m, the LIPM's beyond");
        v.param("max_absorbed_x_m", max_absorbed_x_m, {0.0, 1.0}, "m",
                "sagittal residual the fitted gain applies to (the rest: the LIPM's)");
        v.param("max_absorbed_y_m", max_absorbed_y_m, {0.0, 1.0}, "m",
                "lateral residual the fitted gain applies to (the rest: the LIPM's)");
        v.param("bins", bins, {1, 1000}, "", "phase bins over the nominal step");
        v.param("forgetting", forgetting, {1e-4, 1.0}, "", "EW weight of a new step in the fit");
        v.param("warmup_steps", warmup_steps, {0, 1e6}, "", "steps before the gain is applied");
        v.param("min_excitation_m", min_excitation_m, {0.0, 1.0}, "m",
                "RMS deviation of a bin needed to trust its fit");
        v.param("min_gain_ratio", min_gain_ratio, {0.0, 10.0}, "", "a(s) / LIPM gain, lower clamp");
        v.param("max_gain_ratio", max_gain_ratio, {0.0, 10.0}, "", "a(s) / LIPM gain, upper clamp");
        v.param("max_deviation_m", max_deviation_m, {1e-3, 2.0}, "m",
                "deviations beyond this are not fitted");
    }
};

void validate(const DcmStepModelParams& p);

class DcmStepModel {
  public:
    explicit DcmStepModel(const DcmStepModelParams& params = {});
    /// A deviation d(s) from the limit cycle during the current step (stance frame).
    void record(double phase_fraction, const Eigen::Vector2d& deviation_m);
    /// The step ended (touchdown) with the deviation d(T): one least-squares update per bin
    /// visited in the step, with the bin's mean d(s).
    void endStep(const Eigen::Vector2d& touchdown_deviation_m);
    /// Fitted gain a(s) per axis at the phase fraction s (NaN where not yet identified).
    Eigen::Vector2d gain(double phase_fraction) const;
    /// The factor on the deviation the planner plans on, a(s) / lipm_gain clamped, faded in
    /// over the warm-up; 1 (the LIPM) when disabled or not identified.
    Eigen::Vector2d ratio(double phase_fraction, double lipm_gain) const;
    /// The part of the residual the gait absorbs compared with the LIPM, (1 - ratio) x the
    /// residual, the residual clamped to max_absorbed_*_m when the absorption limit is on: the
    /// planner plans on the residual minus this.
    Eigen::Vector2d absorbed(const Eigen::Vector2d& residual_m, const Eigen::Vector2d& ratio) const;
    int steps() const { return steps_; }
    void reset();
    const DcmStepModelParams& params() const { return params_; }

  private:
    std::size_t bin(double phase_fraction) const;
    DcmStepModelParams params_;
    // Per bin and axis: the sums of d(s) d(T), d(s)^2 and the weight (EW over steps).
    std::vector<Eigen::Vector2d> sxy_, sxx_;
    std::vector<double> w_;
    // This step's samples per bin.
    std::vector<Eigen::Vector2d> step_sum_;
    std::vector<int> step_n_;
    bool step_valid_ = true;
    int steps_ = 0;
};

/// The LIPM's nominal DCM at time t of a step on a stance foot at the origin (stance frame):
/// xi_nom(t) = (u_T + b) e^{omega0 (t - T)}, from stage 1 (landing u_T, offset b, duration T).
Eigen::Vector2d nominalDcm(const NominalStep& nominal, double omega0_rad_s, double time_in_step_s);

}  // namespace stride::planning
