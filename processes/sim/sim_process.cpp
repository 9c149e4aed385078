// sim (stride_proc_sim): the Bullet simulator standing in for the robot below the servo bus. Reads
// SERVO_CMD and SIM_CONTROL; writes SERVO_STATE, IMU, SIM_TRUTH and SIM_CLOCK.
//
// --clock sim (lockstep): this process is the clock master. At each physics step it publishes
// the sensors stamped with simulated time, then SIM_CLOCK, and only steps on when every
// participant has answered (stride::common::LockstepBarrier).
// --clock wall: steps at the physics rate on the wall clock; messages carry wall time.

#include <stride/sim_clock_t.hpp>
#include <stride/sim_sync_t.hpp>

#include <algorithm>
#include <cstdio>

#include "sim_lockstep.hpp"
#include "sim_messages.hpp"
#include "stride/common/lockstep_barrier.hpp"
#include "stride/common/lockstep_pace.hpp"
#include "stride/node/message_checks.hpp"
#include "stride/sim/robot_config.hpp"
#include "stride/sim/world.hpp"

namespace stride::processes {
namespace {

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
            "SERVO_CMD", [this](const servo_cmd_t& m) { onServoCmd(m); }, node::checkServoCmd);
        n.subscribe<sim_control_t>(
            "SIM_CONTROL",
            [this](const sim_control_t& m) {
                const std::string why = applySimControl(world_, robot_, m, paused_);
                if (!why.empty()) node_.reject("SIM_CONTROL", why);
            },
            node::checkSimControl);
        // Clock integrity: only a participant's hello or its answer to a clock already
        // published moves the barrier (counted SIM_SYNC/not_answer otherwise).
        n.subscribe<sim_sync_t>(
            "SIM_SYNC",
            [this](const sim_sync_t& m) {
                if (!barrier_.has(m.process)) {
                    std::fprintf(stderr, "sim: lockstep participant '%s' joined at t=%.3f s\n",
                                 m.process.c_str(), world_.time_s());
                }
                barrier_.onReport(m.process, m.next_due_utime, node::monotonicUs(), m.period_us);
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
        const int64_t start = node::monotonicUs();
        const auto timeout_us = static_cast<int64_t>(settings_.startup_timeout_s * 1e6);
        for (;;) {
            node_.handleOne(20);
            const auto missing = barrier_.missing(settings_.participants);
            if (missing.empty() || node_.stopRequested()) return;
            if (node::monotonicUs() - start > timeout_us) {
                std::string names;
                for (const auto& p : missing) names += " " + p;
                std::fprintf(stderr, "sim: warning: starting without lockstep participants:%s\n",
                             names.c_str());
                return;
            }
        }
    }

  private:
    // Waits until the wall clock allows simulated time t_us (max_real_time_factor). Messages
    // wait in the socket meanwhile (< 1 step).
    void pace(int64_t t_us) {
        const int64_t due = pace_.wakeAtUs(t_us, node::monotonicUs());
        if (due >= 0) node::sleepUntilMonotonicUs(due);
    }

    bool timeUp() const {
        return settings_.max_time_s > 0.0 && world_.time_s() >= settings_.max_time_s;
    }

    void waitForBarrier(int64_t t_us) {
        const int64_t since = node::monotonicUs();
        int64_t last_send = since;
        while (!barrier_.mayAdvance(t_us) && !node_.stopRequested()) {
            node_.handleOne(10);
            const int64_t now = node::monotonicUs();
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
            node_.publish("SERVO_STATE", servoStateMessage(world_, now_us, battery_v_));
            node_.publish("IMU", imuMessage(world_, now_us));
        }
        if (k % settings_.truth_every_steps == 0)
            node_.publish("SIM_TRUTH", truthMessage(world_, now_us));
        publishClock(now_us);
    }

    void publishClock(int64_t now_us) {
        const double rtf = rtf_.update(node::monotonicUs(), world_.time_s());
        clock_published_us_ = now_us;
        node_.publish("SIM_CLOCK", clockMessage(world_, now_us, session_, lockstep_, paused_, rtf));
    }

    void onServoCmd(const servo_cmd_t& m) {
        const std::string why = servoCommands(world_, m, servo_cmds_);
        if (!why.empty()) return node_.reject("SERVO_CMD", why);
        world_.setServoCommand(servo_cmds_);
    }

    node::Node& node_;
    sim::World world_;
    const sim::RobotConfig robot_;
    SimSettings settings_;
    common::LockstepBarrier barrier_;
    bool paused_ = false;
    bool outputs_published_ = false;  // lockstep: the current step's outputs went out
    const int64_t step_us_ = stepUs(world_);
    const int64_t session_ = newSession();  // the clock's sender identity
    const bool lockstep_ = node_.options().clock == node::ClockMode::Sim;
    int64_t clock_published_us_ = -1;  // newest SIM_CLOCK utime published
    const double battery_v_;
    common::LockstepPace pace_{settings_.max_real_time_factor};
    common::RealTimeFactorMeter rtf_;
    std::vector<sim::ServoCommand> servo_cmds_;
};

}  // namespace

std::unique_ptr<node::Process> makeSim(node::Node& n, const sim::WorldParams& wp,
                                       const sim::RobotConfig& robot, const SimSettings& s) {
    return std::make_unique<Sim>(n, wp, robot, s);
}

}  // namespace stride::processes
