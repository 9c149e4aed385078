#include "stride/actuation/torque_command.hpp"

#include <algorithm>
#include <cmath>

namespace stride::actuation {

JointTorque jointTorque(const JointSetpoint& sp, double q_rad, double qd_rad_s,
                        double max_torque_nm) {
    JointTorque out;
    out.demanded_nm = sp.feedforward_torque_nm + sp.stiffness_nm_rad * (sp.position_rad - q_rad) +
                      sp.damping_nm_s_rad * (sp.velocity_rad_s - qd_rad_s);
    out.torque_nm = std::clamp(out.demanded_nm, -max_torque_nm, max_torque_nm);
    out.saturated = std::abs(out.demanded_nm) > max_torque_nm;
    return out;
}

}  // namespace stride::actuation
