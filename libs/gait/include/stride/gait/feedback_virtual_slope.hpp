// Virtual slope walking (fused-angle paper §V-E): when the trunk is tilted sagittally, lift the
// feet more at one swing extremity, as if walking up or down a slope, so a swinging foot does not
// strike the ground early. theta_v = sharp deadband of d_theta, scaled asymmetrically depending on
// whether the robot is tilted in its walking direction; scaled by the sagittal gait command v_gx;
// applied to the inverse kinematic foot height as a linear function of the sagittal swing.
//
// Geometry: a forward tilt (d_theta > 0) lowers the front of the swing, so the feet are lifted
// there; a backward tilt lifts them at the back. Walking forwards, forward tilt uses the
// "ascending" gain (tilted in the walking direction), backward tilt the "descending" gain.
//
// Which legs: the paper (and the reference implementation) raise both feet as a function of their
// swing, as on a real slope. On level ground that puts the front foot of a double support higher
// than the rear one, which tilts the trunk forward by about the virtual slope itself -- the tilt
// that made the slope -- a positive feedback loop of gain ~1 at the geometric gain (seen in the
// simulator, 5.5 N forward for 3 s: d_theta 0.08 -> 0.14 -> 0.20 -> 0.28 -> fall over four
// steps, where the swing-leg form walks on). swing_leg_only lifts the foot only while it is off
// the ground and lowers it again as it takes weight, so the legs still reach the full forward
// swing before contact and the support legs stay level.
#pragma once

namespace stride::gait {

/// Defaults: min angle 0.04 rad (xs1; code/xs0 0.1). Gain: xs1 uses 0.13 m/rad for the adult robot
/// (leg link 0.336 m); scaled by leg length to 0.08 m/rad for the kid-size robot (legs 0.2 m). xs1
/// leaves the descending gain unset, so it defaults to the ascending one. Upstream also ships this
/// disabled (tuning/noLegVirtual), so the defaults are a starting point.
struct VirtualSlopeParams {
    bool enabled = true;
    double min_angle_rad = 0.04;
    double gain_ascending_m_per_rad = 0.08;
    double gain_descending_m_per_rad = 0.08;
    bool swing_leg_only = false;  ///< false: both legs follow the slope (paper); see above

    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled, "§V-E");
        v.param("min_angle_rad", min_angle_rad, {0.0, 1.0}, "rad", "");
        v.param("gain_ascending_m_per_rad", gain_ascending_m_per_rad, {-10.0, 10.0}, "m/rad", "");
        v.param("gain_descending_m_per_rad", gain_descending_m_per_rad, {-10.0, 10.0}, "m/rad", "");
        v.flag("swing_leg_only", swing_leg_only, "lift the swinging foot only");
    }
};

struct VirtualSlopeOutput {
    /// Height difference between the two swing extremities (m): > 0 lift at the front end of the
    /// walking direction's swing, < 0 at the rear. Exactly 0 when disabled.
    double height_gradient_m = 0.0;
    bool swing_leg_only = false;  ///< VirtualSlopeParams::swing_leg_only
};

class VirtualSlope {
  public:
    explicit VirtualSlope(const VirtualSlopeParams& p = {}) : p_(p) {}

    /// pitch_deviation_rad: d_theta (possibly mean filtered by the caller); gcv_x: sagittal gait
    /// command velocity (dimensionless, sign = walking direction).
    VirtualSlopeOutput update(double pitch_deviation_rad, double gcv_x);
    const VirtualSlopeOutput& output() const { return out_; }

    /// Foot height offset (m, >= 0) for a leg at normalised sagittal swing position
    /// swing in [-1, 1] (+1: the touchdown end of the swing in the walking direction, i.e. the
    /// front when walking forwards; -1 the lift-off end): linear in swing, zero at the low end.
    /// support_weight in [0, 1] is the leg's share of the support (1 in single support, 0 in
    /// swing, smooth across double support); with swing_leg_only the offset is scaled by
    /// 1 - support_weight, otherwise support_weight is not used.
    double footHeightOffset(double swing, double support_weight) const;
    static double footHeightOffset(const VirtualSlopeOutput& o, double swing,
                                   double support_weight);
    const VirtualSlopeParams& params() const { return p_; }

  private:
    VirtualSlopeParams p_;
    VirtualSlopeOutput out_;
};

}  // namespace stride::gait
