#include "stride/actuation/actuator_control.hpp"

#include <algorithm>
#include <cmath>

namespace stride::actuation {

double stribeckBeta(double velocity_rad_s, double stribeck_velocity_rad_s) {
    if (stribeck_velocity_rad_s <= 0.0) return 0.0;
    return std::exp(-std::abs(velocity_rad_s) / stribeck_velocity_rad_s);
}

double pGainFor(double compliance, const ActuatorParams& p) {
    return std::max(p.min_p_gain, std::clamp(compliance, 0.0, 1.0) * p.full_p_gain);
}

ServoSetpoint servoSetpoint(const JointSetpoint& cmd, double battery_voltage_v,
                            const ActuatorParams& p, bool use_feedforward) {
    ServoSetpoint out;
    out.p_gain = pGainFor(cmd.compliance, p);
    out.position_rad = cmd.position_rad;
    if (!use_feedforward || battery_voltage_v <= 0.0) return out;
    const double v = cmd.velocity_rad_s;
    const double s = (v > 0.0) - (v < 0.0);
    const double beta = stribeckBeta(v, p.stribeck_velocity_rad_s);
    const double numerator = p.a0_rad_per_nm_v * cmd.feedforward_torque_nm +
                             p.a1_rad_s_per_rad_v * v + p.a2_rad_v * s * (1.0 - beta) +
                             p.a3_rad_v * s * beta;
    const double offset = numerator / (battery_voltage_v * out.p_gain);  // eq. (3)
    out.position_rad += std::clamp(offset, -p.max_offset_rad, p.max_offset_rad);
    return out;
}

}  // namespace stride::actuation
