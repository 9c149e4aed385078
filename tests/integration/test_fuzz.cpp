// Issue 13: structure-aware fuzzing of every channel each process reads, while the closed-loop
// gait walks in lockstep (real group, real LCM, private network namespace). Also run under
// AddressSanitizer / UBSan by `tools/stride sanitize` (ctest label `sanitize`).

#include <gtest/gtest.h>

#include <stride/sim_clock_t.hpp>

#include <algorithm>
#include <sstream>

#include "harness.hpp"
#include "robustness.hpp"

using namespace stride::testing;

TEST(Fuzz, MutatedInputOnEveryChannelWhileWalkingIsCountedWhereItBelongs) {
    // Issue 13: stride-fuzz --mode mutate sends structure-aware mutations of the real messages
    // (string lengths, array sizes, numbers, bit flips, cuts, junk appended, random bodies; the
    // fingerprint kept, stamped with the current simulated time) on every channel a process
    // reads, 1,500 per simulated second (and at least 1,000 per wall-clock second) over 20.5 s
    // of closed-loop walking. Every one of them must
    // be refused by every reader, counted as CHANNEL/<reason> exactly as the fuzzer's own
    // classification says, with no process exit and the robot walking on.
    const double walk_end_s = 24.5;
    auto run =
        runGroupWhile("fuzz-walk", walkScenario("fuzz-walk", walk_end_s),
                      waitUntilRunning() +
                          "$BIN/stride-launch nsexec --run $RUN -- $BIN/stride-fuzz --mode mutate "
                          "--start 3.5 --end 24 "
                          "--rate 1500 --min-wall-rate 1000 --seed 13 --report $RUN/fuzz.txt",
                      {closedLoop()});
    ASSERT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    std::printf("%s", readFile(run.dir + "/during.out").c_str());
    // The fuzzer's report: what it sent, per channel and reason.
    std::map<std::string, std::map<std::string, int64_t>> sent;
    int64_t total = 0;
    double sim_s = 0, wall_s = 0;
    {
        std::istringstream in(readFile(run.dir + "/fuzz.txt"));
        for (std::string key; in >> key;) {
            if (key == "sent")
                in >> total;
            else if (key == "sim_s")
                in >> sim_s;
            else if (key == "wall_s")
                in >> wall_s;
            else if (key == "channel") {
                std::string ch, reason;
                int64_t n = 0;
                in >> ch >> reason >> n;
                sent[ch][reason] = n;
            } else {
                std::string rest;
                std::getline(in, rest);
            }
        }
    }
    std::printf(
        "fuzz: %lld mutated messages over %.2f s simulated (%.0f/s), %.2f s wall "
        "(%.0f/s)\n",
        static_cast<long long>(total), sim_s, total / std::max(sim_s, 1e-9), wall_s,
        total / std::max(wall_s, 1e-9));
    EXPECT_GE(sim_s, 20.0);
    // At least 1,000 per simulated second (the wall-clock rate is printed: no timing asserts).
    EXPECT_GE(static_cast<double>(total), 1000.0 * sim_s);
    // Every channel a process reads was fuzzed, with structural and number mutations.
    for (const auto& [ch, procs] : readers()) {
        ASSERT_TRUE(sent.count(ch)) << ch << " was not fuzzed";
        EXPECT_GT(sent.at(ch)["malformed"], 0) << ch;
    }
    LogReader log(run.logPath());
    const auto status = lastStatus(log);
    for (const auto& p : kProcesses) {
        ASSERT_TRUE(status.count(p)) << p;
        std::printf("%-16s %s\n", p.c_str(), countersText(status.at(p)).c_str());
    }
    // Each rejection counted where it belongs: by every reader of the channel, with the
    // fuzzer's reason, as many as were sent.
    int64_t lost = 0;
    for (const auto& [ch, reasons] : sent) {
        for (const auto& [reason, n] : reasons) {
            for (const auto& p : readers().at(ch)) {
                // Every one, but for datagrams UDP itself dropped: a receiver starved of CPU on
                // an overloaded machine overflows its socket buffer (seen: 3 of 3858).
                const int64_t got = counter(status.at(p), ch + "/" + reason);
                EXPECT_LE(got, n) << p << " " << ch << "/" << reason;
                EXPECT_GE(got, n - std::max<int64_t>(1, n / 200))
                    << p << " " << ch << "/" << reason;
                lost += n - got;
            }
        }
    }
    std::printf("fuzzed datagrams not counted (lost by UDP) over all readers: %lld\n",
                static_cast<long long>(lost));
    // And nothing else: the real traffic was not refused (no out_of_order, future, ...), and
    // no handler threw.
    for (const auto& p : kProcesses) {
        const auto& s = status.at(p);
        for (int i = 0; i < s.num_counters; ++i) {
            const std::string& name = s.counter_name[i];
            const auto slash = name.find('/');
            const std::string ch = name.substr(0, slash), reason = name.substr(slash + 1);
            if (reason == "publish_failed" || name.rfind("lockstep/", 0) == 0) continue;
            const bool fuzzed = sent.count(ch) && sent.at(ch).count(reason);
            EXPECT_TRUE(fuzzed) << p << ": " << name << "=" << s.counter_value[i];
        }
    }
    expectNoRestart(log);
    expectNeverFell(log);
    const double walked = walkedM(log);
    std::printf("walked %.2f m\n", walked);
    EXPECT_GT(walked, 1.0);
    // The scenario ran to its end.
    const auto clocks = log.decode<stride::sim_clock_t>("SIM_CLOCK");
    ASSERT_FALSE(clocks.empty());
    EXPECT_GE(clocks.back().utime, static_cast<int64_t>((walk_end_s + 2.5) * 1e6));
}
