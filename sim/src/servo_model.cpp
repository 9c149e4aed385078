#include "stride/sim/servo_model.hpp"

#include <algorithm>
#include <cmath>

#include "stride/actuation/drive_friction.hpp"

namespace stride::sim {

namespace {
void require(bool ok, const std::string& where, const char* key, const char* reason) {
    if (!ok) {
        throw SimError("sim: servo parameters of " + where + ": '" + key + "' " + reason +
                       "; fix the servo parameters (robot.yaml servo.groups)");
    }
}
bool finite(double v) {
    return std::isfinite(v);
}
}  // namespace

void ServoParams::validate(const std::string& where) const {
    require(finite(torque_constant_nm_per_rad_v) && torque_constant_nm_per_rad_v >= 0, where,
            "torque_constant_nm_per_rad_v", "must be finite and >= 0");
    require(finite(max_torque_nm) && max_torque_nm > 0, where, "max_torque_nm", "must be > 0");
    require(finite(max_velocity_rad_s) && max_velocity_rad_s > 0, where, "max_velocity_rad_s",
            "must be > 0");
    require(finite(nominal_voltage_v) && nominal_voltage_v > 0, where, "nominal_voltage_v",
            "must be > 0");
    require(finite(friction.viscous_nm_s_rad) && friction.viscous_nm_s_rad >= 0, where,
            "viscous_friction_nm_s_rad", "must be >= 0");
    require(finite(friction.coulomb_nm) && friction.coulomb_nm >= 0, where, "coulomb_friction_nm",
            "must be >= 0");
    require(finite(friction.static_nm) && friction.static_nm >= 0, where, "static_friction_nm",
            "must be >= 0");
    require(finite(friction.stribeck_rad_s) && friction.stribeck_rad_s > 0, where,
            "stribeck_velocity_rad_s", "must be > 0");
    require(finite(position_resolution_rad) && position_resolution_rad >= 0, where,
            "position_resolution_rad", "must be >= 0");
    require(finite(ambient_temperature_c), where, "ambient_temperature_c", "must be finite");
    require(finite(heating_c_per_nm2) && heating_c_per_nm2 >= 0, where, "heating_c_per_nm2",
            "must be >= 0");
    require(finite(thermal_time_constant_s) && thermal_time_constant_s > 0, where,
            "thermal_time_constant_s", "must be > 0");
}

ServoParams legServoParams() {
    return ServoParams{};
}

ServoParams armServoParams() {
    ServoParams p;
    p.torque_constant_nm_per_rad_v = 0.0735;
    p.max_torque_nm = 3.0;
    p.max_velocity_rad_s = 7.0;
    p.friction.viscous_nm_s_rad = 0.05;
    p.friction.coulomb_nm = 0.02;
    p.friction.static_nm = 0.04;
    p.heating_c_per_nm2 = 6.0;
    p.thermal_time_constant_s = 200.0;
    return p;
}

double ServoModel::maxTorque(const ServoParams& p, double battery_voltage_v) {
    return p.max_torque_nm * std::max(battery_voltage_v, 0.0) / p.nominal_voltage_v;
}

double ServoModel::noLoadVelocity(const ServoParams& p, double battery_voltage_v) {
    return p.max_velocity_rad_s * std::max(battery_voltage_v, 0.0) / p.nominal_voltage_v;
}

double ServoModel::backEmfDamping(const ServoParams& p) {
    return p.max_torque_nm / p.max_velocity_rad_s;
}

double ServoModel::quantize(const ServoParams& p, double q_rad) {
    if (p.position_resolution_rad <= 0.0) return q_rad;
    return std::round(q_rad / p.position_resolution_rad) * p.position_resolution_rad;
}

double ServoModel::friction(const ServoParams& p, double qd_rad_s) {
    // eq. (2) without tau_d; beta as the igus servo model's exp(-|v| / v_s).
    return actuation::signedFriction(p.friction, qd_rad_s);
}

ServoEffort ServoModel::evaluate(const ServoParams& p, const ServoCommand& cmd, double q_meas_rad,
                                 double qd_rad_s, double battery_voltage_v,
                                 double max_stiffness_nm_rad) {
    ServoEffort e;
    // At rest the full breakaway (static) friction is available to hold the joint.
    double resist = actuation::frictionMagnitude(p.friction, qd_rad_s);
    if (cmd.torque_enabled && cmd.mode == ServoMode::kTorque) {
        // Current-controlled drive: the commanded torque up to the stall torque; the current loop
        // compensates the back-EMF, so only the gearbox friction opposes the motion.
        const double tau_max = maxTorque(p, battery_voltage_v);
        e.motor_torque_nm = std::clamp(cmd.torque_nm, -tau_max, tau_max);
    } else if (cmd.torque_enabled && cmd.mode == ServoMode::kDamping) {
        // Damping mode: a viscous torque, applied like the friction (it can stop the joint, never
        // reverse it), so any damping is stable at the physics step.
        resist += cmd.damping_nm_s_rad * std::abs(qd_rad_s);
    } else if (cmd.torque_enabled) {
        const double tau_max = maxTorque(p, battery_voltage_v);
        // eq. (1), saturated by the driver at full duty.
        const double stiffness = std::min(
            p.torque_constant_nm_per_rad_v * battery_voltage_v * cmd.p_gain, max_stiffness_nm_rad);
        const double tau = stiffness * (cmd.position_rad - q_meas_rad);
        e.motor_torque_nm = std::clamp(tau, -tau_max, tau_max);
        // Torque-speed line: back-EMF of the driven motor, tau_max at rest, 0 at no-load speed.
        resist += backEmfDamping(p) * std::abs(qd_rad_s);
    }
    e.resist_torque_nm = resist;
    return e;
}

double ServoModel::updateTemperature(const ServoParams& p, double temperature_c, double torque_nm,
                                     double dt_s) {
    const double target = p.ambient_temperature_c + p.heating_c_per_nm2 * torque_nm * torque_nm;
    return temperature_c + (target - temperature_c) * (dt_s / p.thermal_time_constant_s);
}

}  // namespace stride::sim
