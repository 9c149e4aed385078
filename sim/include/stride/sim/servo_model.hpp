#pragma once
// Position-controlled servo (Dynamixel MX class) after the fused-angle paper, §III-A:
//   eq. (1)  tau = K_c * V_B * K_p * (q_d - q)
//   eq. (2)  friction: alpha_1 * qd + sgn(qd) * (alpha_2 * (1 - beta) + alpha_3 * beta)
// The motor torque of eq. (1) saturates at the stall torque and falls along the DC motor's
// torque-speed line (back-EMF), which gives the velocity limit. Friction and back-EMF act against
// the motion and never reverse it, so the simulator applies them through an implicit velocity
// constraint capped at the friction magnitude (stable for light links at 1 kHz); the motor torque
// is applied explicitly.
// The same model stands for a torque-controlled drive (ServoMode::kTorque: the commanded torque,
// clamped to the stall torque, plus the gearbox friction; no back-EMF, which the drive's current
// loop compensates) and for its damping mode (kDamping: a viscous torque applied implicitly like
// the friction, stable for any damping).

#include "stride/sim/types.hpp"

#include <limits>
#include <numbers>
#include <string>

namespace stride::sim {

struct ServoParams {
    double torque_constant_nm_per_rad_v = 0.196;  // K_c: torque per (rad * V * p_gain unit)
    double max_torque_nm = 8.0;                   // stall torque at nominal_voltage_v
    double max_velocity_rad_s = 5.5;              // no-load speed at nominal_voltage_v
    double nominal_voltage_v = 15.0;              // voltage at which the two figures above hold
    double viscous_friction_nm_s_rad = 0.15;      // alpha_1, gearbox (also when limp)
    double coulomb_friction_nm = 0.06;            // alpha_2
    double static_friction_nm = 0.10;             // alpha_3 (breakaway)
    double stribeck_velocity_rad_s = 0.1;         // v_s: beta(qd) = exp(-|qd| / v_s)
    double position_resolution_rad = 2.0 * std::numbers::pi / 4096.0;  // encoder step; 0: exact
    double ambient_temperature_c = 25.0;
    double heating_c_per_nm2 = 2.0;  // steady-state temperature rise per (N m)^2
    double thermal_time_constant_s = 300.0;

    // Throws SimError naming `where` when a value is out of range (negative, zero where it
    // divides, non-finite).
    void validate(const std::string& where) const;
};

// Presets: leg servos (MX-106 class, ~8 N m) and arm servos (~3 N m).
ServoParams legServoParams();
ServoParams armServoParams();

struct ServoEffort {
    double motor_torque_nm = 0.0;   // eq. (1), saturated on the torque-speed line; explicit
    double resist_torque_nm = 0.0;  // magnitude of the velocity-opposing torque (friction eq. (2)
                                    // plus back-EMF when enabled); applied implicitly
};

class ServoModel {
  public:
    // Stall torque and no-load speed scale with the battery voltage.
    static double maxTorque(const ServoParams& p, double battery_voltage_v);
    static double noLoadVelocity(const ServoParams& p, double battery_voltage_v);
    // Back-EMF damping of the driven motor: stall torque / no-load speed (voltage independent).
    static double backEmfDamping(const ServoParams& p);
    // Encoder reading of a true position.
    static double quantize(const ServoParams& p, double q_rad);

    // Torques for one control tick, from the encoder position q_meas and the true velocity.
    // max_stiffness_nm_rad caps K_c * V_B * K_p: a numerical safeguard the simulator sets per
    // joint (see SolverParams::servo_stiffness_limit), infinite by default.
    static ServoEffort evaluate(
        const ServoParams& p, const ServoCommand& cmd, double q_meas_rad, double qd_rad_s,
        double battery_voltage_v,
        double max_stiffness_nm_rad = std::numeric_limits<double>::infinity());

    // Friction of eq. (2) alone, signed, as a function of velocity (for tests and plots).
    static double friction(const ServoParams& p, double qd_rad_s);

    // One explicit step of the first-order winding temperature model.
    static double updateTemperature(const ServoParams& p, double temperature_c, double torque_nm,
                                    double dt_s);
};

}  // namespace stride::sim
