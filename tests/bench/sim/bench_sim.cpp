// The simulator's physics alone (issue 17, item 2: what bounds the fast runner): one
// sim::World::step() of the kid robot (config/robots/kid, the sim process's robot.yaml reading),
//  - standing in its halt pose (double support, both soles flat: 8 contact points);
//  - walking: the SERVO_CMD sequence of a lockstep log replayed step by step, open loop
//    (STRIDE_BENCH_SERVO_LOG=RUN/log.lcmlog, e.g. the fast runner's demo run; skipped without it),
//    which is the simulator's physics of that run without the rest of its tick;
//  - the readings a step publishes (servos, IMU, truth), without their encoding.
// Compare with the fast runner's whole compute per simulated ms (stride-bench-report's
// compute-only bound): if Bullet alone is above 100 us per 1 ms step, 10x real time is out of
// reach without changing the physics.
#include <stride/servo_cmd_t.hpp>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "stride/lcmtypes/checked.hpp"
#include "stride/logexport/lcmlog.hpp"
#include "stride/sim/robot_config.hpp"
#include "stride/sim/world.hpp"

namespace {

using namespace stride;

const sim::RobotConfig& kid() {
    static const sim::RobotConfig c =
        sim::loadRobotConfig(std::string(STRIDE_SOURCE_DIR) + "/config/robots/kid/robot.yaml");
    return c;
}

std::unique_ptr<sim::World> standingKid() {
    auto w = std::make_unique<sim::World>(sim::worldParamsFromRobotConfig(kid()));
    w->setServoCommand(kid().haltCommands());
    w->step(500);  // settled on both soles
    return w;
}

void BM_WorldStepKidStanding(benchmark::State& state) {
    auto w = standingKid();
    for (auto _ : state) w->step();
    state.counters["fallen"] = w->truth().fallen ? 1.0 : 0.0;
}
BENCHMARK(BM_WorldStepKidStanding)->Unit(benchmark::kMicrosecond);

void BM_WorldReadingsKid(benchmark::State& state) {
    auto w = standingKid();
    for (auto _ : state) {
        benchmark::DoNotOptimize(w->servos());
        benchmark::DoNotOptimize(w->imu());
        benchmark::DoNotOptimize(w->truth());
    }
}
BENCHMARK(BM_WorldReadingsKid)->Unit(benchmark::kMicrosecond);

// The servo commands of a log, in order, each with the simulated step it applies from (a SERVO_CMD
// stamped at step k reaches the world with the answers to clock k: it drives the step k -> k+1).
struct LoggedCommand {
    int64_t step = 0;
    std::vector<sim::ServoCommand> commands;
};

std::vector<LoggedCommand> readServoCommands(const std::string& path, const sim::World& w) {
    std::vector<LoggedCommand> out;
    logexport::LogReader reader(path);
    logexport::LogEvent ev;
    while (reader.next(ev)) {
        if (ev.channel != "SERVO_CMD") continue;
        servo_cmd_t m;
        if (!lcmtypes::safeDecode(ev.data.data(), ev.data.size(), m).ok()) continue;
        LoggedCommand c;
        c.step = m.utime / 1000;
        c.commands.resize(w.numJoints());
        for (int k = 0; k < m.num_joints; ++k) {
            auto& s = c.commands[w.jointIndex(m.name[static_cast<std::size_t>(k)])];
            s.position_rad = m.position_rad[static_cast<std::size_t>(k)];
            s.p_gain = m.p_gain[static_cast<std::size_t>(k)];
            s.torque_enabled = m.torque_enabled != 0;
        }
        out.push_back(std::move(c));
    }
    return out;
}

void BM_WorldStepKidReplayingLoggedServoCommands(benchmark::State& state) {
    const char* path = std::getenv("STRIDE_BENCH_SERVO_LOG");
    if (path == nullptr || *path == '\0') {
        state.SkipWithError("set STRIDE_BENCH_SERVO_LOG to a lockstep run's log.lcmlog");
        return;
    }
    auto params = sim::worldParamsFromRobotConfig(kid());
    // Until the first SERVO_CMD the servos hold the halt pose, as in the sim process.
    const auto start = [&] {
        auto world = std::make_unique<sim::World>(params);
        world->setServoCommand(kid().haltCommands());
        return world;
    };
    auto w = start();
    const auto cmds = readServoCommands(path, *w);
    if (cmds.empty()) {
        state.SkipWithError("no SERVO_CMD in the log");
        return;
    }
    // One iteration is the whole logged run, so that its standing start does not dominate.
    int64_t steps = 0;
    for (auto _ : state) {
        state.PauseTiming();
        w = start();
        state.ResumeTiming();
        std::size_t next = 0;
        while (next < cmds.size()) {
            while (next < cmds.size() && cmds[next].step <= w->stepCount()) {
                w->setServoCommand(cmds[next].commands);
                ++next;
            }
            w->step();
            ++steps;
        }
    }
    state.counters["logged_commands"] = static_cast<double>(cmds.size());
    state.counters["fallen"] = w->truth().fallen ? 1.0 : 0.0;
    // CPU seconds per step (Google Benchmark divides rates by the CPU time; shown with its SI
    // prefix: "95u" is 95 us).
    state.counters["per_step"] = benchmark::Counter(
        static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_WorldStepKidReplayingLoggedServoCommands)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
