#pragma once
// Actuator control scheme of the fused-angle paper, §III-A.
//
// Each servo is a pure proportional position controller, tau = K_c V_B K_p (q_d - q) (eq. 1).
// To produce a desired output torque tau_d while moving at qdot against viscous, Coulomb and
// Stribeck friction (eq. 2), the position setpoint is offset from the desired position (eq. 3):
//   q_d = q + (a0 tau_d + a1 qdot + a2 s (1 - beta) + a3 s beta) / (V_B K_p),
//   s = sgn(qdot), beta = exp(-|qdot| / v_s)  (Stribeck curve).
// As on the robot, q and qdot are the *commanded* position and velocity: using measured values
// would close a second, uncontrolled loop around the servo.

namespace stride::actuation {

struct ActuatorParams {
    double a0_rad_per_nm_v = 0.0;     // 1 / K_c: torque term (includes the motor constant)
    double a1_rad_s_per_rad_v = 0.0;  // viscous friction term
    double a2_rad_v = 0.0;            // Coulomb friction term
    double a3_rad_v = 0.0;            // static (Stribeck) friction term
    double stribeck_velocity_rad_s = 0.1;
    double full_p_gain = 32.0;    // K_p at compliance 1 (servo firmware units)
    double min_p_gain = 2.0;      // never command a gain below this (servo goes limp)
    double max_offset_rad = 0.5;  // bound on the feed-forward offset |q_d - q|
    template <class V>
    void describe(V& v) {
        v.param("a0_rad_per_nm_v", a0_rad_per_nm_v, {0.0, 1e3}, "rad/(N m V)",
                "eq. (3) torque term, 1 / K_c");
        v.param("a1_rad_s_per_rad_v", a1_rad_s_per_rad_v, {0.0, 1e3}, "rad s/(rad V)",
                "eq. (3) viscous friction term");
        v.param("a2_rad_v", a2_rad_v, {0.0, 1e3}, "rad/V", "eq. (3) Coulomb friction term");
        v.param("a3_rad_v", a3_rad_v, {0.0, 1e3}, "rad/V", "eq. (3) static (Stribeck) term");
        v.param("stribeck_velocity_rad_s", stribeck_velocity_rad_s, {1e-4, 10.0}, "rad/s",
                "Stribeck velocity of the static friction weight beta");
        v.param("full_p_gain", full_p_gain, {0.0, 1e4}, "", "servo P gain at compliance 1");
        v.param("min_p_gain", min_p_gain, {0.0, 1e4}, "",
                "never command a gain below this (the servo goes limp)");
        v.param("max_offset_rad", max_offset_rad, {0.0, 3.0}, "rad",
                "bound on the feed-forward offset |q_d - q|");
    }
};

struct JointSetpoint {
    double position_rad = 0.0;
    double velocity_rad_s = 0.0;
    double feedforward_torque_nm = 0.0;
    double compliance = 1.0;  // effort in [0, 1]: fraction of the full P gain
    // Torque robots (CommandMode::kTorque, torque_command.hpp): joint PD about position_rad /
    // velocity_rad_s on top of feedforward_torque_nm. kDamping: damping only.
    double stiffness_nm_rad = 0.0;
    double damping_nm_s_rad = 0.0;
};

struct ServoSetpoint {
    double position_rad = 0.0;
    double p_gain = 0.0;
};

// Stribeck weighting beta(qdot) in [0, 1] (1 at rest, -> 0 when moving fast).
double stribeckBeta(double velocity_rad_s, double stribeck_velocity_rad_s);

// P gain for a compliance value: compliance * full gain, at least min_p_gain.
double pGainFor(double compliance, const ActuatorParams& p);

// eq. (3). `use_feedforward` false: raw command (q_d = q), only the gain is mapped.
ServoSetpoint servoSetpoint(const JointSetpoint& cmd, double battery_voltage_v,
                            const ActuatorParams& p, bool use_feedforward);

}  // namespace stride::actuation
