#pragma once
// Joint torque of a torque-controlled robot's command (JOINT_CMD MODE_TORQUE), evaluated by the
// servo driver at its own rate on the newest measured joint state:
//   tau = tau_ff + K_p (q_d - q) + K_d (qd_d - qd),  clamped to +-tau_max (robot.yaml limits).
// The joint PD lets a slower controller (walking_control) stay stiff at the driver's rate; with
// K_p = K_d = 0 the controller's torque passes unchanged. Saturation is reported, not hidden: the
// driver counts it per joint (PROC_STATUS "saturated/<joint>") and flags it in JOINT_STATE.

#include "stride/actuation/actuator_control.hpp"

namespace stride::actuation {

struct JointTorque {
    double torque_nm = 0.0;    // after the clamp
    double demanded_nm = 0.0;  // before it
    bool saturated = false;    // |demanded| > max_torque_nm
};

// `max_torque_nm` > 0 (infinite: no clamp).
JointTorque jointTorque(const JointSetpoint& setpoint, double q_rad, double qd_rad_s,
                        double max_torque_nm);

}  // namespace stride::actuation
