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

#include "stride/robot/robot_yaml.hpp"
#include "stride/sim/types.hpp"

#include <limits>
#include <string>

namespace stride::sim {

// One joint's servo: robot.yaml's drive group (robot::DriveParams, its friction eq. (2) in
// actuation::DriveFriction) and the servo bus's ambient temperature.
struct ServoParams : robot::DriveParams {
    double ambient_temperature_c = 25.0;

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

    // Friction of eq. (2) alone, signed, as a function of velocity (for tests and plots;
    // actuation::signedFriction).
    static double friction(const ServoParams& p, double qd_rad_s);

    // One explicit step of the first-order winding temperature model.
    static double updateTemperature(const ServoParams& p, double temperature_c, double torque_nm,
                                    double dt_s);
};

}  // namespace stride::sim
