#include "sim_messages.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <random>

#include "stride/node/wire_vectors.hpp"

namespace stride::processes {

using node::put3;
using node::putQ;
using node::v3;

int64_t newSession() {
    std::random_device rd;
    const uint64_t v = (static_cast<uint64_t>(rd()) << 32) ^ rd() ^ static_cast<uint64_t>(getpid());
    return static_cast<int64_t>(v == 0 ? 1 : v);
}

int64_t stepUs(const sim::World& world) {
    return static_cast<int64_t>(std::llround(world.timeStep_s() * 1e6));
}

sim_clock_t clockMessage(const sim::World& world, int64_t now_us, int64_t session, bool lockstep,
                         bool paused, double real_time_factor) {
    sim_clock_t c{};
    c.utime = now_us;
    c.step = world.stepCount();
    c.step_us = stepUs(world);
    c.session = session;
    c.lockstep = lockstep;
    c.paused = paused;
    c.real_time_factor = real_time_factor;
    return c;
}

servo_state_t servoStateMessage(const sim::World& world, int64_t now_us, double battery_v) {
    const auto readings = world.servos();
    servo_state_t m{};
    m.utime = now_us;
    m.num_joints = static_cast<int32_t>(readings.size());
    m.name = world.jointNames();
    for (const auto& r : readings) {
        m.position_rad.push_back(r.position_rad);
        m.velocity_rad_s.push_back(r.velocity_rad_s);
        m.torque_nm.push_back(r.torque_nm);
        m.temperature_c.push_back(r.temperature_c);
    }
    m.battery_voltage_v = battery_v;
    return m;
}

imu_t imuMessage(const sim::World& world, int64_t now_us) {
    const auto r = world.imu();
    imu_t m{};
    m.utime = now_us;
    m.seq = r.seq;
    put3(r.gyro_rad_s, m.gyro_rad_s);
    put3(r.accel_m_s2, m.accel_m_s2);
    m.temperature_c = r.temperature_c;
    return m;
}

sim_truth_t truthMessage(const sim::World& world, int64_t now_us) {
    const auto t = world.truth();
    sim_truth_t m{};
    m.utime = now_us;
    put3(t.base_pos_m, m.base_pos_m);
    putQ(t.base_quat, m.base_quat_wxyz);
    put3(t.base_lin_vel_m_s, m.base_lin_vel_m_s);
    put3(t.base_ang_vel_rad_s, m.base_ang_vel_rad_s);
    putQ(t.imu_quat, m.imu_quat_wxyz);
    put3(t.com_pos_m, m.com_pos_m);
    put3(t.com_vel_m_s, m.com_vel_m_s);
    for (int f = 0; f < 2; ++f) {
        put3(t.feet[f].sole_pos_m, m.foot_pos_m[f]);
        putQ(t.feet[f].sole_quat, m.foot_quat_wxyz[f]);
        put3(t.feet[f].force_n, m.contact_force_n[f]);
        put3(t.feet[f].cop_m, m.cop_m[f]);
        m.contact[f] = t.feet[f].contact;
    }
    put3(t.gyro_bias_rad_s, m.gyro_bias_rad_s);
    put3(t.gyro_scale, m.gyro_scale);
    m.imu_temperature_c = t.imu_temperature_c;
    m.fallen = t.fallen;
    m.ground_height_m = t.ground_height_m;
    for (int f = 0; f < 2; ++f) {
        for (int c = 0; c < 4; ++c) m.foot_corner_height_m[f][c] = t.feet[f].corner_height_m[c];
        m.foot_contact_points[f] = static_cast<int8_t>(std::min(t.feet[f].contact_points, 127));
    }
    m.ground_model = world.groundModel() == sim::GroundModel::kSoft ? sim_control_t::GROUND_SOFT
                                                                    : sim_control_t::GROUND_RIGID;
    m.num_joints = static_cast<int32_t>(t.joint_pos_rad.size());
    m.joint_name = world.jointNames();
    m.joint_pos_rad = t.joint_pos_rad;
    m.joint_vel_rad_s = t.joint_vel_rad_s;
    return m;
}

std::string servoCommands(const sim::World& world, const servo_cmd_t& m,
                          std::vector<sim::ServoCommand>& out) {
    out.assign(world.numJoints(), sim::ServoCommand{});
    std::vector<bool> seen(world.numJoints(), false);
    for (int k = 0; k < m.num_joints; ++k) {
        std::size_t j;
        try {
            j = world.jointIndex(m.name[k]);
        } catch (const std::exception&) {
            return "unknown_joint";
        }
        out[j].position_rad = m.position_rad[k];
        out[j].p_gain = m.p_gain[k];
        out[j].torque_enabled = m.torque_enabled != 0;
        out[j].mode = m.mode[k] == servo_cmd_t::MODE_TORQUE    ? sim::ServoMode::kTorque
                      : m.mode[k] == servo_cmd_t::MODE_DAMPING ? sim::ServoMode::kDamping
                                                               : sim::ServoMode::kPosition;
        out[j].torque_nm = m.torque_nm[k];
        out[j].damping_nm_s_rad = m.damping_nm_s_rad[k];
        seen[j] = true;
    }
    for (bool s : seen)
        if (!s) return "missing_joint";
    return "";
}

std::string applySimControl(sim::World& world, const sim::RobotConfig& robot,
                            const sim_control_t& m, bool& paused) {
    try {
        switch (m.command) {
            case sim_control_t::PUSH:
                world.applyPush(m.link.empty() ? robot.body.trunk_link : m.link, v3(m.force_n),
                                v3(m.point_m), m.duration_s);
                break;
            case sim_control_t::RESET:
                world.reset(robot.halt_positions_rad);
                world.setServoCommand(robot.haltCommands());
                break;
            case sim_control_t::PAUSE:
                paused = true;
                break;
            case sim_control_t::RESUME:
                paused = false;
                break;
            case sim_control_t::TERRAIN:
                world.setTerrain(m.step_height_m, m.step_x_m, m.slope_rad);
                break;
            case sim_control_t::GROUND:
                world.setGroundModel(m.ground_model == sim_control_t::GROUND_SOFT
                                         ? sim::GroundModel::kSoft
                                         : sim::GroundModel::kRigid);
                std::fprintf(stderr, "sim: ground contact model %s at t=%.3f s\n",
                             sim::toString(world.groundModel()), world.time_s());
                break;
            case sim_control_t::IMU_ERRORS:
                world.imuModel().setGyroBias(v3(m.gyro_bias_rad_s));
                world.imuModel().setGyroScaleOverride(v3(m.gyro_scale));
                world.imuModel().setTemperature(m.temperature_c);
                break;
            case sim_control_t::TRUNK_HOLD:
                if (m.enable && m.duration_s > 0 && world.trunkHeld()) {
                    world.moveHeldTrunk(v3(m.hold_pos_m), v3(m.hold_rpy_rad), m.duration_s);
                } else {
                    world.holdTrunk(m.enable, v3(m.hold_pos_m), v3(m.hold_rpy_rad));
                }
                break;
            default:
                return "unknown_command";
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sim: SIM_CONTROL command %d refused: %s\n", m.command, e.what());
        return "refused";
    }
    return "";
}

}  // namespace stride::processes
