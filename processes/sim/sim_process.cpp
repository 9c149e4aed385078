// sim (stride_proc_sim): the Bullet simulator standing in for the robot below the servo bus. Reads
// SERVO_CMD and SIM_CONTROL; writes SERVO_STATE, IMU, SIM_TRUTH and SIM_CLOCK.
//
// --clock sim (lockstep): this process is the clock master. At each physics step it publishes
// the sensors stamped with simulated time, then SIM_CLOCK, and only steps on when every
// participant has answered (stride::common::LockstepBarrier).
// --clock wall: steps at the physics rate on the wall clock; messages carry wall time.

#include <stride/imu_t.hpp>
#include <stride/servo_cmd_t.hpp>
#include <stride/servo_state_t.hpp>
#include <stride/sim_clock_t.hpp>
#include <stride/sim_control_t.hpp>
#include <stride/sim_sync_t.hpp>
#include <stride/sim_truth_t.hpp>

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <random>

#include "sim_process.hpp"
#include "stride/common/lockstep_barrier.hpp"
#include "stride/common/params.hpp"
#include "stride/node/options.hpp"
#include "stride/node/wire_vectors.hpp"
#include "stride/sim/initial_motion.hpp"
#include "stride/sim/robot_config.hpp"
#include "stride/sim/world.hpp"

namespace stride::processes {
namespace {

// A non-zero random id for this simulator run.
int64_t newSession() {
    std::random_device rd;
    const uint64_t v = (static_cast<uint64_t>(rd()) << 32) ^ rd() ^ static_cast<uint64_t>(getpid());
    return static_cast<int64_t>(v == 0 ? 1 : v);
}

int64_t monoUs() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

using node::put3;
using node::putQ;

struct SimSettings {
    int sensor_every_steps = 1;
    int truth_every_steps = 1;
    std::vector<std::string> participants;
    common::LockstepParams lockstep;
    double startup_timeout_s = 30.0;
    double max_time_s = 0.0;  // > 0: exit after this much simulated time
    // Lockstep pace: > 0 caps simulated time at this multiple of the wall clock (1.0 for an
    // operator at the wheel: teleop's seconds are the robot's); 0 runs as fast as the group can.
    double max_real_time_factor = 0.0;
};

class Sim : public node::Process, public node::ClockMaster {
  public:
    Sim(node::Node& n, const sim::WorldParams& wp, sim::RobotConfig robot, SimSettings s)
        : node_(n),
          world_(wp),
          robot_(std::move(robot)),
          settings_(std::move(s)),
          barrier_(settings_.lockstep),
          battery_v_(wp.battery_voltage_v) {
        n.subscribe<servo_cmd_t>(
            "SERVO_CMD", [this](const servo_cmd_t& m) { onServoCmd(m); },
            [](const servo_cmd_t& m) -> std::string {
                if (!node::allFinite(m.position_rad) || !node::allFinite(m.p_gain) ||
                    !node::allFinite(m.torque_nm) || !node::allFinite(m.damping_nm_s_rad))
                    return "nan";
                for (double g : m.p_gain) {
                    if (g < 0.0 || g > 254.0) return "range";
                }
                for (int8_t mode : m.mode) {
                    if (mode < servo_cmd_t::MODE_POSITION || mode > servo_cmd_t::MODE_DAMPING)
                        return "mode";
                }
                for (double d : m.damping_nm_s_rad) {
                    if (d < 0.0) return "range";
                }
                return "";
            });
        n.subscribe<sim_control_t>(
            "SIM_CONTROL", [this](const sim_control_t& m) { onControl(m); },
            [](const sim_control_t& m) -> std::string {
                if (!node::allFinite(m.force_n, 3) || !node::allFinite(m.point_m, 3) ||
                    !std::isfinite(m.duration_s) || !std::isfinite(m.step_height_m) ||
                    !std::isfinite(m.step_x_m) || !std::isfinite(m.slope_rad) ||
                    !node::allFinite(m.gyro_bias_rad_s, 3) || !node::allFinite(m.gyro_scale, 3) ||
                    !std::isfinite(m.temperature_c) || !node::allFinite(m.hold_pos_m, 3) ||
                    !node::allFinite(m.hold_rpy_rad, 3))
                    return "nan";
                if (m.duration_s < 0.0 || m.duration_s > 60.0) return "range";
                if (m.command == sim_control_t::GROUND &&
                    m.ground_model != sim_control_t::GROUND_RIGID &&
                    m.ground_model != sim_control_t::GROUND_SOFT)
                    return "range";
                return "";
            });
        // Clock integrity: only a participant's hello or its answer to a clock already
        // published moves the barrier (counted SIM_SYNC/not_answer otherwise).
        n.subscribe<sim_sync_t>(
            "SIM_SYNC",
            [this](const sim_sync_t& m) {
                if (!barrier_.has(m.process)) {
                    std::fprintf(stderr, "sim: lockstep participant '%s' joined at t=%.3f s\n",
                                 m.process.c_str(), world_.time_s());
                }
                barrier_.onReport(m.process, m.next_due_utime, monoUs(), m.period_us);
            },
            [this](const sim_sync_t& m) {
                return barrier_.checkReport(m.process, m.utime, m.next_due_utime, m.period_us,
                                            clock_published_us_);
            });
        // Until the first SERVO_CMD the servos hold the halt pose, as the robot's servos would
        // hold the pose they were powered up in.
        world_.setServoCommand(robot_.haltCommands());
    }

    ClockMaster* clockMaster() override { return this; }

    // Lockstep: the simulator owns time (see node::ClockMaster). The order of operations is
    // publish(k), answers(k), advance, publish(k+1), ...: the world advances past step k only
    // once every participant answered its clock. Advancing and publishing the next step are one
    // tick, so PROC_STATUS's compute time of the simulator includes the physics.
    bool step() override {
        const bool advance = outputs_published_ && !paused_;
        const int64_t t_us = (world_.stepCount() + (advance ? 1 : 0)) * step_us_;
        bool over = false;
        if (!paused_) {
            pace(t_us);
            node_.runTick(
                [&](int64_t now) {
                    if (advance) world_.step();
                    if (timeUp()) {
                        over = true;
                        return;
                    }
                    publishOutputs(now);
                    outputs_published_ = true;
                },
                t_us, t_us);
        }
        if (over) return false;
        waitForBarrier(t_us);
        return true;
    }

    // Real time: one physics step per wall-clock tick.
    void tick(int64_t now_us) override {
        if (paused_) return;
        world_.step();
        publishOutputs(now_us);
        if (timeUp()) node_.stop();
    }

    void waitForParticipants() override {
        const int64_t start = monoUs();
        for (;;) {
            node_.handleOne(20);
            bool all = true;
            for (const auto& p : settings_.participants) all = all && barrier_.has(p);
            if (all) return;
            if (node_.stopRequested()) return;
            if (monoUs() - start > static_cast<int64_t>(settings_.startup_timeout_s * 1e6)) {
                std::string missing;
                for (const auto& p : settings_.participants) {
                    if (!barrier_.has(p)) missing += " " + p;
                }
                std::fprintf(stderr, "sim: warning: starting without lockstep participants:%s\n",
                             missing.c_str());
                return;
            }
        }
    }

  private:
    // Waits until the wall clock allows simulated time t_us (max_real_time_factor). A run that
    // fell behind by more than kPaceMaxLagUs (load, a pause) starts a new reference instead of
    // catching up at full speed. Messages wait in the socket meanwhile (< 1 step).
    void pace(int64_t t_us) {
        if (settings_.max_real_time_factor <= 0.0) return;
        constexpr int64_t kPaceMaxLagUs = 100000;
        const int64_t wall = monoUs();
        const int64_t due =
            pace_wall0_us_ + static_cast<int64_t>(static_cast<double>(t_us - pace_sim0_us_) /
                                                  settings_.max_real_time_factor);
        if (pace_wall0_us_ < 0 || wall - due > kPaceMaxLagUs) {
            pace_wall0_us_ = wall;
            pace_sim0_us_ = t_us;
            return;
        }
        if (due <= wall) return;
        const timespec ts{static_cast<time_t>(due / 1000000),
                          static_cast<long>((due % 1000000) * 1000)};
        while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
        }
    }

    bool timeUp() const {
        return settings_.max_time_s > 0.0 && world_.time_s() >= settings_.max_time_s;
    }

    void waitForBarrier(int64_t t_us) {
        const int64_t since = monoUs();
        int64_t last_send = since;
        while (!barrier_.mayAdvance(t_us) && !node_.stopRequested()) {
            node_.handleOne(10);
            const int64_t now = monoUs();
            if (barrier_.shouldResend(last_send, now)) {
                publishClock(t_us);
                last_send = now;
            }
            for (const auto& name : barrier_.dropStale(t_us, since, now)) {
                std::fprintf(
                    stderr,
                    "sim: lockstep participant '%s' silent for %.1f s at t=%.3f s: dropped\n",
                    name.c_str(), settings_.lockstep.drop_after_s, t_us * 1e-6);
                node_.counters().increment("lockstep/dropped_" + name);
            }
        }
        // Commands that arrived with the answers apply from this step on.
        node_.drain();
    }

    void publishOutputs(int64_t now_us) {
        const int64_t k = world_.stepCount();
        if (k % settings_.sensor_every_steps == 0) {
            publishServoState(now_us);
            publishImu(now_us);
        }
        if (k % settings_.truth_every_steps == 0) publishTruth(now_us);
        publishClock(now_us);
    }

    void publishServoState(int64_t now_us) {
        const auto readings = world_.servos();
        servo_state_t m{};
        m.utime = now_us;
        m.num_joints = static_cast<int32_t>(readings.size());
        m.name = world_.jointNames();
        for (const auto& r : readings) {
            m.position_rad.push_back(r.position_rad);
            m.velocity_rad_s.push_back(r.velocity_rad_s);
            m.torque_nm.push_back(r.torque_nm);
            m.temperature_c.push_back(r.temperature_c);
        }
        m.battery_voltage_v = battery_v_;
        node_.publish("SERVO_STATE", m);
    }

    void publishImu(int64_t now_us) {
        const auto r = world_.imu();
        imu_t m{};
        m.utime = now_us;
        m.seq = r.seq;
        put3(r.gyro_rad_s, m.gyro_rad_s);
        put3(r.accel_m_s2, m.accel_m_s2);
        m.temperature_c = r.temperature_c;
        node_.publish("IMU", m);
    }

    void publishTruth(int64_t now_us) {
        const auto t = world_.truth();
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
        m.ground_model = world_.groundModel() == sim::GroundModel::kSoft
                             ? sim_control_t::GROUND_SOFT
                             : sim_control_t::GROUND_RIGID;
        m.num_joints = static_cast<int32_t>(t.joint_pos_rad.size());
        m.joint_name = world_.jointNames();
        m.joint_pos_rad = t.joint_pos_rad;
        m.joint_vel_rad_s = t.joint_vel_rad_s;
        node_.publish("SIM_TRUTH", m);
    }

    void publishClock(int64_t now_us) {
        sim_clock_t c{};
        c.utime = now_us;
        c.step = world_.stepCount();
        c.step_us = step_us_;
        c.session = session_;
        c.lockstep = node_.options().clock == node::ClockMode::Sim;
        c.paused = paused_;
        const int64_t wall = monoUs();
        if (rtf_wall_start_ < 0) {
            rtf_wall_start_ = wall;
            rtf_sim_start_ = world_.time_s();
        } else if (wall - rtf_wall_start_ >= 1000000) {
            rtf_ = (world_.time_s() - rtf_sim_start_) /
                   (1e-6 * static_cast<double>(wall - rtf_wall_start_));
            rtf_wall_start_ = wall;
            rtf_sim_start_ = world_.time_s();
        }
        c.real_time_factor = rtf_;
        clock_published_us_ = now_us;
        node_.publish("SIM_CLOCK", c);
    }

    void onServoCmd(const servo_cmd_t& m) {
        std::vector<sim::ServoCommand> cmds(world_.numJoints());
        std::vector<bool> seen(world_.numJoints(), false);
        for (int k = 0; k < m.num_joints; ++k) {
            std::size_t j;
            try {
                j = world_.jointIndex(m.name[k]);
            } catch (const std::exception&) {
                return node_.reject("SERVO_CMD", "unknown_joint");
            }
            cmds[j].position_rad = m.position_rad[k];
            cmds[j].p_gain = m.p_gain[k];
            cmds[j].torque_enabled = m.torque_enabled != 0;
            cmds[j].mode = m.mode[k] == servo_cmd_t::MODE_TORQUE    ? sim::ServoMode::kTorque
                           : m.mode[k] == servo_cmd_t::MODE_DAMPING ? sim::ServoMode::kDamping
                                                                    : sim::ServoMode::kPosition;
            cmds[j].torque_nm = m.torque_nm[k];
            cmds[j].damping_nm_s_rad = m.damping_nm_s_rad[k];
            seen[j] = true;
        }
        for (bool s : seen) {
            if (!s) return node_.reject("SERVO_CMD", "missing_joint");
        }
        world_.setServoCommand(cmds);
    }

    void onControl(const sim_control_t& m) {
        const auto v3 = [](const double* p) { return Eigen::Vector3d(p[0], p[1], p[2]); };
        try {
            switch (m.command) {
                case sim_control_t::PUSH:
                    world_.applyPush(m.link.empty() ? robot_.trunk_link : m.link, v3(m.force_n),
                                     v3(m.point_m), m.duration_s);
                    break;
                case sim_control_t::RESET:
                    world_.reset(robot_.halt_positions_rad);
                    world_.setServoCommand(robot_.haltCommands());
                    break;
                case sim_control_t::PAUSE:
                    paused_ = true;
                    break;
                case sim_control_t::RESUME:
                    paused_ = false;
                    break;
                case sim_control_t::TERRAIN:
                    world_.setTerrain(m.step_height_m, m.step_x_m, m.slope_rad);
                    break;
                case sim_control_t::GROUND:
                    world_.setGroundModel(m.ground_model == sim_control_t::GROUND_SOFT
                                              ? sim::GroundModel::kSoft
                                              : sim::GroundModel::kRigid);
                    std::fprintf(stderr, "sim: ground contact model %s at t=%.3f s\n",
                                 sim::toString(world_.groundModel()), world_.time_s());
                    break;
                case sim_control_t::IMU_ERRORS:
                    world_.imuModel().setGyroBias(v3(m.gyro_bias_rad_s));
                    world_.imuModel().setGyroScaleOverride(v3(m.gyro_scale));
                    world_.imuModel().setTemperature(m.temperature_c);
                    break;
                case sim_control_t::TRUNK_HOLD:
                    if (m.enable && m.duration_s > 0 && world_.trunkHeld()) {
                        world_.moveHeldTrunk(v3(m.hold_pos_m), v3(m.hold_rpy_rad), m.duration_s);
                    } else {
                        world_.holdTrunk(m.enable, v3(m.hold_pos_m), v3(m.hold_rpy_rad));
                    }
                    break;
                default:
                    return node_.reject("SIM_CONTROL", "unknown_command");
            }
        } catch (const std::exception& e) {
            std::fprintf(stderr, "sim: SIM_CONTROL command %d refused: %s\n", m.command, e.what());
            node_.reject("SIM_CONTROL", "refused");
        }
    }

    node::Node& node_;
    sim::World world_;
    const sim::RobotConfig robot_;
    SimSettings settings_;
    common::LockstepBarrier barrier_;
    bool paused_ = false;
    bool outputs_published_ = false;  // lockstep: the current step's outputs went out
    // The clock's sender identity: step size and a random non-zero id of this run.
    const int64_t step_us_ = static_cast<int64_t>(std::llround(world_.timeStep_s() * 1e6));
    const int64_t session_ = newSession();
    int64_t clock_published_us_ = -1;  // newest SIM_CLOCK utime published
    const double battery_v_;
    int64_t pace_wall0_us_ = -1;  // pace(): wall and simulated time of the reference
    int64_t pace_sim0_us_ = 0;
    int64_t rtf_wall_start_ = -1;
    double rtf_sim_start_ = 0.0;
    double rtf_ = 0.0;
};

}  // namespace

void addSimOptions(CLI::App& app, SimCommandLine& cl) {
    app.add_option("--seed", cl.seed, "IMU noise seed");
    app.add_option("--max-time", cl.max_time_s, "exit after this much simulated time (s)");
}

node::ProcessSpec simSpec(const node::ProcessArgs& args, const SimCommandLine& cl) {
    const std::string name = "sim";
    auto cfg = node::loadProcessSection(args, name);
    const auto p = common::readParams<SimProcessParams>(cfg);
    const double physics_hz = p.physics_rate_hz;
    SimSettings s;
    s.max_time_s = cl.max_time_s;
    s.sensor_every_steps =
        std::max(1, static_cast<int>(std::lround(physics_hz / p.sensor_rate_hz)));
    s.truth_every_steps = std::max(1, static_cast<int>(std::lround(physics_hz / p.truth_rate_hz)));
    s.participants =
        cfg.optionalSection("lockstep").get<std::vector<std::string>>("participants", {});
    s.startup_timeout_s = p.lockstep.startup_timeout_s;
    s.lockstep.resend_after_s = p.lockstep.resend_after_s;
    s.lockstep.drop_after_s = p.lockstep.drop_after_s;
    s.max_real_time_factor = p.lockstep.max_real_time_factor;
    common::Config node_cfg = common::Config::fromString("rate_hz: " + std::to_string(physics_hz));
    auto opts = node::nodeOptions(name, args, node_cfg);
    auto robot = sim::loadRobotConfig(args.robot_dir + "/robot.yaml");
    auto wp = sim::worldParamsFromRobotConfig(robot);
    wp.solver.time_step_s = 1.0 / physics_hz;
    wp.solver.substeps = p.solver.substeps;
    wp.solver.solver_iterations = p.solver.iterations;
    wp.solver.contact_erp = p.solver.contact_erp;
    wp.seed = cl.seed;
    // Ground contact: Bullet multiplies the ground's and the link's coefficients.
    wp.contact.ground_friction = p.contact.ground_friction;
    wp.contact.restitution = p.contact.restitution;
    // Ground model at start-up (a scenario's ground event switches it) and the soft ground's
    // spring-damper per contact point (steering paper §6.3).
    wp.contact.ground_model = p.contact.ground_model;
    wp.contact.soft_stiffness_n_m = p.contact.soft.stiffness_n_m;
    wp.contact.soft_damping_n_s_m = p.contact.soft.damping_n_s_m;
    sim::readInitialMotion(cfg.optionalSection("initial_state"), wp);  // a start in motion
    cfg.finish();
    node::saveResolvedConfig(args, name, cfg);
    return {opts, [wp, robot, s](node::Node& n) -> std::unique_ptr<node::Process> {
                return std::make_unique<Sim>(n, wp, robot, s);
            }};
}

}  // namespace stride::processes
