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

/// The LIPM's nominal DCM at time t of a step on a stance foot at the origin (stance frame):
/// xi_nom(t) = (u_T + b) e^{omega0 (t - T)}, from stage 1 (landing u_T, offset b, duration T).
Eigen::Vector2d nominalDcm(const NominalStep& nominal, double omega0_rad_s, double time_in_step_s);

}  // namespace stride::planning
