// stride-fuzz: publishes untrusted input on the group's input channels; every process must count
// and reject it and keep running.
//
//  --mode junk (default): random bytes, truncated messages, and well-formed messages whose
//    numbers are NaN / Inf, for a given wall-clock time (the bad-input test, standing).
//  --mode mutate: structure-aware mutations (tools/fuzz/mutator.hpp) of the real messages it
//    hears on every channel a process reads (a built message where none is heard), stamped with
//    the current simulated time so that only the validators can reject them, at a rate per
//    simulated second, between two simulated times. Each mutation is classified by the same
//    structural check the processes run (malformed / nan / huge); one that passes (a flip
//    inside a value) is not sent: a plausible wrong value is not bad input. --report FILE
//    writes what was sent per channel and reason, for the test to compare with PROC_STATUS.
//  --mode wait: returns once the simulated time reaches --start (test scripts that act at a
//    simulated time, whatever the real-time factor).
//  --mode forge-clock: at simulated time --start, forged lockstep clock messages, once each: a
//    SIM_CLOCK of the live simulator --jump seconds ahead (the next step number but not its
//    time; and a consistent one far ahead), one of another session, and for every participant
//    heard a SIM_SYNC answer that claims it is not due for --jump seconds. Valid messages in
//    every field: only the clock integrity rules can refuse them.

#include <lcm/lcm-cpp.hpp>

#include <CLI/CLI.hpp>
#include <stride/calib_cmd_t.hpp>
#include <stride/est_state_t.hpp>
#include <stride/estop_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/imu_t.hpp>
#include <stride/joint_cmd_t.hpp>
#include <stride/joint_state_t.hpp>
#include <stride/nav_goal_t.hpp>
#include <stride/servo_cmd_t.hpp>
#include <stride/servo_state_t.hpp>
#include <stride/sim_clock_t.hpp>
#include <stride/sim_control_t.hpp>
#include <stride/sim_sync_t.hpp>
#include <stride/sim_truth_t.hpp>
#include <stride/step_plan_t.hpp>
#include <stride/walk_cmd_t.hpp>

#include <chrono>
#include <cstdio>

#include "mutator.hpp"
#include "stride/lcmschema/check.hpp"
#include "stride/lcmtypes/checked.hpp"
#include "stride/model/kid_robot.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <thread>

namespace lcmschema = stride::lcmschema;
using stride::fuzz::Mutation;
using stride::fuzz::mutationName;
using stride::fuzz::Mutator;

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

}  // namespace

static int runJunk(lcm::LCM& lc, double duration_s, double rate_hz, uint64_t seed) {
    std::mt19937_64 rng(seed);
    const std::vector<std::string> channels = {
        "IMU",         "SERVO_STATE", "SERVO_CMD", "JOINT_STATE", "JOINT_CMD",
        "EST_STATE",   "WALK_CMD",    "NAV_GOAL",  "STEP_PLAN",   "GAIT_STATE",
        "SIM_CONTROL", "CALIB_CMD",   "ESTOP",     "SIM_SYNC",    "SIM_CLOCK"};
    const auto names = stride::model::kidJointOrder();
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
        // Each a well-formed message with bad numbers (stamps do not matter: they must be
        // rejected first), then truncated.
        const auto send = [&](const char* channel, auto m, auto fill) {
            fill(m);
            publishEncoded(lc, channel, m, rng, sent);
        };
        send("IMU", stride::imu_t{}, [&](auto& m) {
            m.gyro_rad_s[round % 3] = bad;
            m.accel_m_s2[2] = bad;
        });
        send("SERVO_STATE", stride::servo_state_t{}, [&](auto& m) {
            m.num_joints = nj;
            m.name = names;
            m.position_rad.assign(nj, bad);
            m.velocity_rad_s.assign(nj, 0.0);
            m.torque_nm.assign(nj, 0.0);
            m.temperature_c.assign(nj, 30.0);
            m.battery_voltage_v = 15.0;
        });
        send("JOINT_STATE", stride::joint_state_t{}, [&](auto& m) {
            m.num_joints = nj;
            m.name = names;
            m.position_rad.assign(nj, bad);
            m.velocity_rad_s.assign(nj, bad);
            m.torque_nm.assign(nj, 0.0);
            m.command_torque_nm.assign(nj, bad);
            m.torque_saturated.assign(nj, false);
        });
        send("SERVO_CMD", stride::servo_cmd_t{}, [&](auto& m) {
            m.num_joints = nj;
            m.name = names;
            m.position_rad.assign(nj, bad);
            m.p_gain.assign(nj, 20.0);
            m.torque_enabled = true;
            m.mode.assign(nj, static_cast<int8_t>(round % 4));  // 3: not a mode
            m.torque_nm.assign(nj, bad);
            m.damping_nm_s_rad.assign(nj, round % 2 ? -1.0 : bad);
        });
        send("JOINT_CMD", stride::joint_cmd_t{}, [&](auto& m) {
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
        });
        send("EST_STATE", stride::est_state_t{}, [&](auto& m) {
            m.quat_wxyz[0] = bad;
            m.com_pos_m[0] = bad;
            m.dcm_m[0] = bad;
        });
        send("WALK_CMD", stride::walk_cmd_t{}, [&](auto& m) {
            m.walk = true;
            m.vx_m_s = bad;
        });
        send("NAV_GOAL", stride::nav_goal_t{}, [&](auto& m) {
            m.mode = stride::nav_goal_t::MODE_DESTINATION;
            m.target_x_m = bad;
        });
        send("STEP_PLAN", stride::step_plan_t{}, [&](auto& m) {
            m.valid = true;
            m.step_duration_s = bad;
        });
        send("GAIT_STATE", stride::gait_state_t{}, [&](auto& m) { m.phase_rad = bad; });
        send("SIM_CONTROL", stride::sim_control_t{}, [&](auto& m) {
            m.command = stride::sim_control_t::PUSH;
            m.link = "trunk";
            m.force_n[0] = bad;
            m.duration_s = 0.1;
        });
        send("CALIB_CMD", stride::calib_cmd_t{}, [&](auto& m) {
            m.kind = stride::calib_cmd_t::GYRO_SCALE_LOW;
            m.duration_s = bad;
        });
        ++round;
        next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
        std::this_thread::sleep_until(next);
    }
    std::printf("stride-fuzz: %ld bad messages published in %lld rounds\n", sent,
                static_cast<long long>(round));
    return 0;
}

namespace {

// Every channel a process of the group reads (tests/integration/test_robustness.cpp lists the
// readers), with its type; the base message is the last real one heard, else a built one.
struct Target {
    std::string channel;
    std::string type;
    std::vector<uint8_t> base;
    bool heard = false;
};

template <typename Msg>
std::vector<uint8_t> encoded(const Msg& m) {
    std::vector<uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(b.data(), 0, static_cast<int>(b.size()));
    return b;
}

class MutateRun {
  public:
    MutateRun(lcm::LCM& lc, const lcmschema::Schema& schema, uint64_t seed)
        : lc_(lc), schema_(schema), mutator_(schema.checker(), seed), rng_(seed) {
        auto add = [&](const char* ch, const char* type, std::vector<uint8_t> base) {
            targets_.push_back({ch, type, std::move(base), false});
        };
        // Channels with no traffic while walking get a built message.
        stride::nav_goal_t nav{};
        nav.mode = stride::nav_goal_t::MODE_DIRECTION;
        stride::sim_control_t ctl{};
        ctl.command = stride::sim_control_t::PUSH;
        ctl.link = "trunk";
        stride::calib_cmd_t cal{};
        cal.kind = stride::calib_cmd_t::GYRO_BIAS;
        cal.duration_s = 1.0;
        stride::estop_t stop{};
        stop.source = "fuzz";
        // The others are replaced by the real message as soon as one is heard.
        add("IMU", "stride.imu_t", encoded(stride::imu_t{}));
        add("SERVO_STATE", "stride.servo_state_t", encoded(stride::servo_state_t{}));
        add("SERVO_CMD", "stride.servo_cmd_t", encoded(stride::servo_cmd_t{}));
        add("JOINT_STATE", "stride.joint_state_t", encoded(stride::joint_state_t{}));
        add("JOINT_CMD", "stride.joint_cmd_t", encoded(stride::joint_cmd_t{}));
        add("EST_STATE", "stride.est_state_t", encoded(stride::est_state_t{}));
        add("GAIT_STATE", "stride.gait_state_t", encoded(stride::gait_state_t{}));
        add("STEP_PLAN", "stride.step_plan_t", encoded(stride::step_plan_t{}));
        add("WALK_CMD", "stride.walk_cmd_t", encoded(stride::walk_cmd_t{}));
        add("SIM_TRUTH", "stride.sim_truth_t", encoded(stride::sim_truth_t{}));
        add("SIM_CLOCK", "stride.sim_clock_t", encoded(stride::sim_clock_t{}));
        add("SIM_SYNC", "stride.sim_sync_t", encoded(stride::sim_sync_t{}));
        add("NAV_GOAL", "stride.nav_goal_t", encoded(nav));
        add("SIM_CONTROL", "stride.sim_control_t", encoded(ctl));
        add("CALIB_CMD", "stride.calib_cmd_t", encoded(cal));
        add("ESTOP", "stride.estop_t", encoded(stop));
        for (auto& t : targets_) {
            const auto* st = schema_.find(t.type);
            if (st == nullptr) throw std::runtime_error("stride-fuzz: no type " + t.type);
            fingerprint_[t.channel] = st->fingerprint;
        }
        lc_.subscribe(".*", &MutateRun::onMessage, this);
    }

    int run(double start_s, double end_s, double rate_per_sim_s, double min_wall_rate,
            const std::string& report) {
        const auto wall0 = std::chrono::steady_clock::now();
        std::chrono::steady_clock::time_point fuzz_wall0{}, fuzz_wall1{};
        int64_t start_us = static_cast<int64_t>(start_s * 1e6);
        const int64_t end_us = static_cast<int64_t>(end_s * 1e6);
        double owed = 0.0;  // messages due and not yet sent
        int64_t last_clock = -1;
        auto last_wall = wall0;
        std::size_t next_target = 0;
        int kind = 0;
        bool started = false;
        while (clock_us_ < end_us) {
            lc_.handleTimeout(20);
            while (lc_.handleTimeout(0) > 0) {
            }
            if (clock_us_ < start_us) continue;
            if (!started) {
                started = true;
                fuzz_wall0 = std::chrono::steady_clock::now();
                last_clock = clock_us_;
                last_wall = fuzz_wall0;
                std::fprintf(stderr, "stride-fuzz: mutating from t=%.3f s\n", clock_us_ * 1e-6);
            }
            // Per simulated second, and at least min_wall_rate per wall second when the group
            // runs slower than real time.
            const auto now = std::chrono::steady_clock::now();
            owed +=
                std::max(rate_per_sim_s * 1e-6 * static_cast<double>(clock_us_ - last_clock),
                         min_wall_rate * std::chrono::duration<double>(now - last_wall).count());
            last_clock = clock_us_;
            last_wall = now;
            int tries = 0;
            while (owed >= 1.0 && tries < 100000) {
                ++tries;
                Target& t = targets_[next_target];
                next_target = (next_target + 1) % targets_.size();
                const auto want = static_cast<Mutation>(kind);
                kind = (kind + 1) % static_cast<int>(Mutation::kCount);
                Mutation applied;
                const uint64_t fp = fingerprint_.at(t.channel);
                auto msg = mutator_.mutate(fp, t.base, clock_us_, want, applied);
                const auto verdict = schema_.checker().check(fp, msg.data(), msg.size());
                if (verdict.ok()) {
                    ++passed_;
                    continue;
                }
                lc_.publish(t.channel, msg.data(), static_cast<unsigned>(msg.size()));
                ++sent_[t.channel][lcmschema::verdictReason(verdict.verdict)];
                ++by_mutation_[mutationName(applied)];
                ++total_;
                owed -= 1.0;
            }
        }
        fuzz_wall1 = std::chrono::steady_clock::now();
        const double wall_s = std::chrono::duration<double>(fuzz_wall1 - fuzz_wall0).count();
        const double sim_s = 1e-6 * static_cast<double>(clock_us_ - start_us);
        std::ostringstream o;
        o << "sent " << total_ << "\nsim_s " << sim_s << "\nwall_s " << wall_s << "\npassed_unsent "
          << passed_ << "\n";
        for (const auto& [ch, reasons] : sent_)
            for (const auto& [reason, n] : reasons)
                o << "channel " << ch << " " << reason << " " << n << "\n";
        for (const auto& [m, n] : by_mutation_) o << "mutation " << m << " " << n << "\n";
        for (const auto& t : targets_)
            o << "base " << t.channel << " " << (t.heard ? "heard" : "built") << "\n";
        std::fprintf(stderr,
                     "stride-fuzz: %lld mutated messages in %.2f s simulated (%.0f/s), "
                     "%.2f s wall (%.0f/s); %lld valid mutations not sent\n",
                     static_cast<long long>(total_), sim_s, total_ / std::max(sim_s, 1e-9), wall_s,
                     total_ / std::max(wall_s, 1e-9), static_cast<long long>(passed_));
        (void)wall0;
        if (!report.empty()) std::ofstream(report) << o.str();
        std::printf("%s", o.str().c_str());
        return 0;
    }

  private:
    void onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
        const auto it = fingerprint_.find(channel);
        if (it == fingerprint_.end()) return;
        const auto* d = static_cast<const uint8_t*>(rbuf->data);
        // Only real messages become bases: our own mutations (heard back) fail the check.
        if (!schema_.checker().check(it->second, d, rbuf->data_size).ok()) return;
        for (auto& t : targets_) {
            if (t.channel != channel) continue;
            t.base.assign(d, d + rbuf->data_size);
            t.heard = true;
        }
        if (channel == "SIM_CLOCK") {
            stride::sim_clock_t c;
            if (c.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) > 0 &&
                c.utime > clock_us_) {
                clock_us_ = c.utime;
                last_clock_ = c;
            }
        } else if (channel == "SIM_SYNC") {
            stride::sim_sync_t m;
            if (m.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) > 0 && m.utime >= 0)
                syncs_[m.process] = m;
        }
    }

  public:
    // wait mode.
    int waitFor(double start_s) {
        while (clock_us_ < static_cast<int64_t>(start_s * 1e6))
            if (!pump()) return clockLost(start_s);
        return 0;
    }

    // forge-clock mode.
    int forgeClock(double start_s, double jump_s) {
        const auto start_us = static_cast<int64_t>(start_s * 1e6);
        // Listen for 0.1 s of simulated time at least: every participant answers within it.
        while (clock_us_ < 0)
            if (!pump()) return clockLost(start_s);
        const int64_t listen_from = clock_us_;
        while (clock_us_ < start_us || clock_us_ - listen_from < 100000)
            if (!pump()) return clockLost(start_s);
        const int64_t jump_us = static_cast<int64_t>(jump_s * 1e6);
        stride::sim_clock_t c = last_clock_;
        const stride::sim_clock_t live = c;
        c.step += 1;
        c.utime += jump_us;  // the next step's number, a time far ahead
        lc_.publish("SIM_CLOCK", &c);
        c = live;
        c.step += jump_us / std::max<int64_t>(1, c.step_us);
        c.utime = c.step * c.step_us;  // consistent, but not the next step
        lc_.publish("SIM_CLOCK", &c);
        c = live;
        c.session ^= 0x5a5a;
        c.step += 1;
        c.utime += c.step_us;  // the next step, from another simulator
        lc_.publish("SIM_CLOCK", &c);
        int forged_syncs = 0;
        for (const auto& [name, m] : syncs_) {
            stride::sim_sync_t s = m;
            s.utime = live.utime;
            s.next_due_utime = live.utime + jump_us;
            lc_.publish("SIM_SYNC", &s);
            ++forged_syncs;
        }
        std::printf("forged at %lld us: 3 SIM_CLOCK, %d SIM_SYNC\n",
                    static_cast<long long>(live.utime), forged_syncs);
        return 0;
    }

  private:
    // One wait for LCM; false once SIM_CLOCK has not advanced for kClockLostS of wall time (the
    // group ended, or never started, before the awaited time: an error, not a hang).
    bool pump() {
        static constexpr double kClockLostS = 10.0;
        const int64_t before = clock_us_;
        lc_.handleTimeout(20);
        const auto now = std::chrono::steady_clock::now();
        if (clock_us_ != before) last_advance_ = now;
        return std::chrono::duration<double>(now - last_advance_).count() < kClockLostS;
    }
    int clockLost(double start_s) const {
        std::fprintf(stderr,
                     "stride-fuzz: the simulated clock stopped at %.3f s before %.3f s "
                     "(no SIM_CLOCK for 10 s)\n",
                     static_cast<double>(clock_us_) * 1e-6, start_s);
        return 1;
    }

    std::chrono::steady_clock::time_point last_advance_ = std::chrono::steady_clock::now();
    std::map<std::string, stride::sim_sync_t> syncs_;
    stride::sim_clock_t last_clock_{};

    lcm::LCM& lc_;
    const lcmschema::Schema& schema_;
    Mutator mutator_;
    std::mt19937_64 rng_;
    std::vector<Target> targets_;
    std::map<std::string, uint64_t> fingerprint_;
    int64_t clock_us_ = -1;
    std::map<std::string, std::map<std::string, int64_t>> sent_;
    std::map<std::string, int64_t> by_mutation_;
    int64_t total_ = 0, passed_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Publish bad input on Stride's input channels"};
    std::string mode = "junk";
    double duration_s = 5.0;
    double rate_hz = 50.0;
    uint64_t seed = 7;
    double start_s = 0.0, end_s = 10.0;
    std::string report;
    double jump_s = 30.0;
    app.add_option("--mode", mode, "junk, mutate, forge-clock or wait")
        ->check(CLI::IsMember({"junk", "mutate", "forge-clock", "wait"}));
    app.add_option("--jump", jump_s, "forge-clock: how far ahead the forged time is (s)");
    app.add_option("--duration", duration_s, "junk: wall-clock seconds");
    app.add_option("--rate", rate_hz,
                   "junk: rounds per second (one of each kind per channel per round); mutate: "
                   "mutated messages per simulated second, over all channels");
    double min_wall_rate = 0.0;
    app.add_option("--min-wall-rate", min_wall_rate,
                   "mutate: at least this many per wall-clock second too (slow groups)");
    app.add_option("--start", start_s, "mutate: simulated time to start at (s)");
    app.add_option("--end", end_s, "mutate: simulated time to stop at (s)");
    app.add_option("--report", report, "mutate: write the counts sent to this file");
    app.add_option("--seed", seed, "random seed");
    CLI11_PARSE(app, argc, argv);

    lcm::LCM lc;
    if (!lc.good()) {
        std::fprintf(stderr, "stride-fuzz: cannot open LCM (multicast route?)\n");
        return 1;
    }
    if (mode == "junk") return runJunk(lc, duration_s, rate_hz, seed);
    try {
        MutateRun run(lc, stride::lcmtypes::schema(), seed);
        if (mode == "forge-clock") return run.forgeClock(start_s, jump_s);
        if (mode == "wait") return run.waitFor(start_s);
        return run.run(start_s, end_s, rate_hz, min_wall_rate, report);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "stride-fuzz: %s\n", e.what());
        return 1;
    }
}
