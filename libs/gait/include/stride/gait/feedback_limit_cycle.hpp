// Expected fused angle limit cycles as parametrised sine functions of the gait phase, and the fused
// angle deviations d_theta, d_phi from them (fused-angle paper §V, first paragraphs).
#pragma once

#include <vector>

#include "stride/gait/feedback_types.hpp"

namespace stride::gait {

/// expected(mu) = offset + magnitude * sin(mu - phase), per axis.
/// Defaults: the roll limit cycle of the only tuned upstream config (xs1: magnitude 0.0485 rad,
/// phase -0.5 rad; its maximum lies in the right support half (0, pi), as the phase convention of
/// feedback_types.hpp requires). Pitch: no limit cycle, no offset (xs0). Identify both for a robot
/// with fitLimitCycle() on walking-in-place data.
struct LimitCycleParams {
    double roll_offset_rad = 0.0;
    double roll_magnitude_rad = 0.0485;
    double roll_phase_rad = -0.5;
    double pitch_offset_rad = 0.0;
    double pitch_magnitude_rad = 0.0;
    double pitch_phase_rad = 0.0;
    /// Add the gait's own intended sagittal lean (CpgOutput::lean_pitch_rad: forward when
    /// walking forward) to the expected pitch: a commanded lean is not a disturbance, and the
    /// integral feedback would otherwise wind up against it.
    bool include_gait_lean = true;

    template <class V>
    void describe(V& v) {
        v.param("roll_offset_rad", roll_offset_rad, {-0.5, 0.5}, "rad", "expected roll: offset");
        v.param("roll_magnitude_rad", roll_magnitude_rad, {0.0, 0.5}, "rad", "... + magnitude");
        v.param("roll_phase_rad", roll_phase_rad, {-7.0, 7.0}, "rad", "... sin(mu + phase)");
        v.param("pitch_offset_rad", pitch_offset_rad, {-0.5, 0.5}, "rad", "expected pitch");
        v.param("pitch_magnitude_rad", pitch_magnitude_rad, {0.0, 0.5}, "rad", "");
        v.param("pitch_phase_rad", pitch_phase_rad, {-7.0, 7.0}, "rad", "");
        v.flag("include_gait_lean", include_gait_lean, "the CPG's commanded lean is expected");
    }
};

class ExpectedLimitCycle {
  public:
    explicit ExpectedLimitCycle(const LimitCycleParams& p = {}) : p_(p) {}

    double expectedRoll(double mu) const;
    double expectedPitch(double mu) const;
    /// d_phi = phi_B - expected roll, d_theta = theta_B - expected pitch.
    FusedDeviation deviation(double fused_roll_rad, double fused_pitch_rad, double mu) const;
    const LimitCycleParams& params() const { return p_; }

  private:
    LimitCycleParams p_;
};

struct SineFit {
    double offset_rad = 0.0, magnitude_rad = 0.0, phase_rad = 0.0;
    double rms_residual_rad = 0.0;
};

/// Least-squares fit of angle ≈ offset + magnitude sin(mu - phase) (magnitude >= 0) to samples of
/// the gait phase and a fused angle, e.g. from walking in place. Throws std::invalid_argument for
/// fewer than 3 samples or mismatched sizes, std::runtime_error if the phases do not cover enough
/// of the cycle to separate sine and cosine.
SineFit fitLimitCycle(const std::vector<double>& mu, const std::vector<double>& angle_rad);

}  // namespace stride::gait
