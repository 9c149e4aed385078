#include "stride/gait/feedback_virtual_slope.hpp"

#include <cmath>

#include "stride/math/smooth.hpp"

namespace stride::gait {

VirtualSlopeOutput VirtualSlope::update(double dev, double gcv_x) {
    out_ = {};
    if (!p_.enabled || !std::isfinite(dev) || !std::isfinite(gcv_x)) return out_;
    const double db = math::sharpDeadband(dev, p_.min_angle_rad);
    // Tilted in the walking direction: "ascending" (as walking up a slope).
    const double gain =
        (dev * gcv_x > 0.0) ? p_.gain_ascending_m_per_rad : p_.gain_descending_m_per_rad;
    // theta_v * v_gx: with the normalised swing measured along the walking direction, the sign of
    // v_gx turns "lift at the touchdown end" into front or back as the tilt requires.
    out_.height_gradient_m = gain * db * gcv_x;
    out_.swing_leg_only = p_.swing_leg_only;
    return out_;
}

double VirtualSlope::footHeightOffset(const VirtualSlopeOutput& o, double swing,
                                      double support_weight) {
    const double s = math::coerce(swing, -1.0, 1.0);
    const double h = o.height_gradient_m;
    // 0.5 (s + 1) h for h > 0 (zero at the lift-off end), 0.5 (s - 1) h for h < 0 (zero at the
    // touchdown end): never below the nominal height.
    const double slope = h >= 0.0 ? 0.5 * (s + 1.0) * h : 0.5 * (s - 1.0) * h;
    // The support weight is 0 all through the swing and rises across the double support after
    // touchdown (h > 0: the lift fades as the foot takes weight) and falls across the one
    // before lift-off (h < 0: it fades in as the foot unloads), so the offset stays continuous.
    return o.swing_leg_only ? (1.0 - math::coerce(support_weight, 0.0, 1.0)) * slope : slope;
}

double VirtualSlope::footHeightOffset(double swing, double support_weight) const {
    return footHeightOffset(out_, swing, support_weight);
}

}  // namespace stride::gait
