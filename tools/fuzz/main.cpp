// stride-fuzz: publishes untrusted input on the group's input channels — random bytes, truncated
// messages, and well-formed messages whose numbers are NaN / Inf — for a given wall-clock time.
// Used by the bad-input test; every process must count and reject these and keep running.

#include <lcm/lcm-cpp.hpp>

#include <CLI/CLI.hpp>
#include <stride/calib_cmd_t.hpp>
#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/imu_t.hpp>
#include <stride/joint_cmd_t.hpp>
#include <stride/joint_state_t.hpp>
#include <stride/nav_goal_t.hpp>
#include <stride/servo_cmd_t.hpp>
#include <stride/servo_state_t.hpp>
#include <stride/sim_control_t.hpp>
#include <stride/step_plan_t.hpp>
#include <stride/walk_cmd_t.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <thread>

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <typename Msg>
void publishEncoded(lcm::LCM& lc, const std::string& channel, const Msg& m, std::mt19937_64& rng,
                    long& sent) {
    std::vector<uint8_t> buf(m.getEncodedSize());
    m.encode(buf.data(), 0, static_cast<int>(buf.size()));
    lc.publish(channel, buf.data(), static_cast<unsigned>(buf.size()));
    // The same message truncated at a random length: undecodable.
    const auto cut = static_cast<unsigned>(rng() % buf.size());
    lc.publish(channel, buf.data(), cut);
    sent += 2;
}

std::vector<std::string> jointNames() {
    return {"left_hip_yaw",         "left_hip_roll",       "left_hip_pitch",
            "left_knee_pitch",      "left_ankle_pitch",    "left_ankle_roll",
            "right_hip_yaw",        "right_hip_roll",      "right_hip_pitch",
            "right_knee_pitch",     "right_ankle_pitch",   "right_ankle_roll",
            "left_shoulder_pitch",  "left_shoulder_roll",  "left_elbow_pitch",
            "right_shoulder_pitch", "right_shoulder_roll", "right_elbow_pitch"};
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Publish random bytes and NaN-filled messages on Stride's input channels"};
    double duration_s = 5.0;
    double rate_hz = 50.0;
    uint64_t seed = 7;
    app.add_option("--duration", duration_s, "wall-clock seconds");
    app.add_option("--rate", rate_hz, "rounds per second (one of each kind per channel per round)");
    app.add_option("--seed", seed, "random seed");
    CLI11_PARSE(app, argc, argv);

    lcm::LCM lc;
    if (!lc.good()) {
        std::fprintf(stderr, "stride-fuzz: cannot open LCM (multicast route?)\n");
        return 1;
    }
    std::mt19937_64 rng(seed);
    const std::vector<std::string> channels = {
        "IMU",         "SERVO_STATE", "SERVO_CMD", "JOINT_STATE", "JOINT_CMD",
        "EST_STATE",   "WALK_CMD",    "NAV_GOAL",  "STEP_PLAN",   "GAIT_STATE",
        "SIM_CONTROL", "CALIB_CMD",   "ESTOP",     "SIM_SYNC",    "SIM_CLOCK"};
    const auto names = jointNames();
    const int nj = static_cast<int>(names.size());
    long sent = 0;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
    const auto period = std::chrono::duration<double>(1.0 / rate_hz);
    auto next = std::chrono::steady_clock::now();
    int64_t round = 0;
    while (std::chrono::steady_clock::now() < end) {
        // Random bytes, of random length, on every channel.
        for (const auto& ch : channels) {
            std::vector<uint8_t> junk(1 + rng() % 600);
            for (auto& b : junk) b = static_cast<uint8_t>(rng());
            lc.publish(ch, junk.data(), static_cast<unsigned>(junk.size()));
            ++sent;
        }
        const double bad = (round % 2) ? kNaN : kInf;
        const int64_t t = 0;  // stamps of bad messages do not matter: they must be rejected first
        {
            stride::imu_t m{};
            m.utime = t;
            m.gyro_rad_s[round % 3] = bad;
            m.accel_m_s2[2] = bad;
            publishEncoded(lc, "IMU", m, rng, sent);
        }
        {
            stride::servo_state_t m{};
            m.utime = t;
            m.num_joints = nj;
            m.name = names;
            m.position_rad.assign(nj, bad);
            m.velocity_rad_s.assign(nj, 0.0);
            m.torque_nm.assign(nj, 0.0);
            m.temperature_c.assign(nj, 30.0);
            m.battery_voltage_v = 15.0;
            publishEncoded(lc, "SERVO_STATE", m, rng, sent);
        }
        {
            stride::joint_state_t m{};
            m.utime = t;
            m.num_joints = nj;
            m.name = names;
            m.position_rad.assign(nj, bad);
            m.velocity_rad_s.assign(nj, bad);
            m.torque_nm.assign(nj, 0.0);
            m.command_torque_nm.assign(nj, bad);
            m.torque_saturated.assign(nj, false);
            publishEncoded(lc, "JOINT_STATE", m, rng, sent);
        }
        {
            stride::servo_cmd_t m{};
            m.utime = t;
            m.num_joints = nj;
            m.name = names;
            m.position_rad.assign(nj, bad);
            m.p_gain.assign(nj, 20.0);
            m.torque_enabled = true;
            m.mode.assign(nj, static_cast<int8_t>(round % 4));  // 3: not a mode
            m.torque_nm.assign(nj, bad);
            m.damping_nm_s_rad.assign(nj, round % 2 ? -1.0 : bad);
            publishEncoded(lc, "SERVO_CMD", m, rng, sent);
        }
        {
            stride::joint_cmd_t m{};
            m.utime = t;
            m.num_joints = nj;
            m.name = names;
            m.position_rad.assign(nj, bad);
            m.velocity_rad_s.assign(nj, 0.0);
            m.acceleration_rad_s2.assign(nj, 0.0);
            m.feedforward_torque_nm.assign(nj, 0.0);
            m.compliance.assign(nj, 0.5);
            m.mode = static_cast<int8_t>(round % 3);  // 2: not a mode
            m.stiffness_nm_rad.assign(nj, round % 2 ? -1.0 : bad);
            m.damping_nm_s_rad.assign(nj, bad);
            publishEncoded(lc, "JOINT_CMD", m, rng, sent);
        }
        {
            stride::est_state_t m{};
            m.utime = t;
            m.quat_wxyz[0] = bad;
            m.com_pos_m[0] = bad;
            m.dcm_m[0] = bad;
            publishEncoded(lc, "EST_STATE", m, rng, sent);
        }
        {
            stride::walk_cmd_t m{};
            m.utime = t;
            m.walk = true;
            m.vx_m_s = bad;
            publishEncoded(lc, "WALK_CMD", m, rng, sent);
        }
        {
            stride::nav_goal_t m{};
            m.utime = t;
            m.mode = stride::nav_goal_t::MODE_DESTINATION;
            m.target_x_m = bad;
            publishEncoded(lc, "NAV_GOAL", m, rng, sent);
        }
        {
            stride::step_plan_t m{};
            m.utime = t;
            m.valid = true;
            m.step_duration_s = bad;
            publishEncoded(lc, "STEP_PLAN", m, rng, sent);
        }
        {
            stride::gait_state_t m{};
            m.utime = t;
            m.phase_rad = bad;
            publishEncoded(lc, "GAIT_STATE", m, rng, sent);
        }
        {
            stride::sim_control_t m{};
            m.utime = t;
            m.command = stride::sim_control_t::PUSH;
            m.link = "trunk";
            m.force_n[0] = bad;
            m.duration_s = 0.1;
            publishEncoded(lc, "SIM_CONTROL", m, rng, sent);
        }
        {
            stride::calib_cmd_t m{};
            m.utime = t;
            m.kind = stride::calib_cmd_t::GYRO_SCALE_LOW;
            m.duration_s = bad;
            publishEncoded(lc, "CALIB_CMD", m, rng, sent);
        }
        ++round;
        next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
        std::this_thread::sleep_until(next);
    }
    std::printf("stride-fuzz: %ld bad messages published in %lld rounds\n", sent,
                static_cast<long long>(round));
    return 0;
}
