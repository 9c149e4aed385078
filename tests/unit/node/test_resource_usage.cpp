// The exit line of a process's cost (resource_usage.hpp): what getrusage reports and the line
// stride-bench-report reads back from the launcher's logs.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <random>
#include <string>

#include "stride/node/resource_usage.hpp"

using namespace stride;

TEST(ResourceUsage, CountsTheCpuTimeSpentAndTheBlockingWaits) {
    const node::ResourceUsage before = node::resourceUsageOfThisProcess();
    // Work until the CPU clock has moved by at least 20 ms (no wall time is looked at).
    volatile double x = 0.0;
    node::ResourceUsage after = before;
    while (after.cpuUs() - before.cpuUs() < 20000) {
        for (int i = 0; i < 100000; ++i) x = x + std::sqrt(static_cast<double>(i));
        after = node::resourceUsageOfThisProcess();
    }
    EXPECT_GE(after.cpu_user_us, before.cpu_user_us);
    EXPECT_GE(after.cpu_sys_us, before.cpu_sys_us);
    // Sleeping blocks: each sleep is at least one voluntary switch.
    for (int i = 0; i < 5; ++i) usleep(1000);
    const node::ResourceUsage slept = node::resourceUsageOfThisProcess();
    EXPECT_GE(slept.voluntary_switches, after.voluntary_switches + 5);
    EXPECT_GE(slept.involuntary_switches, after.involuntary_switches);
}

TEST(ResourceUsage, TheExitLineReadsBackWithOrWithoutALogPrefixAndOtherLinesDoNot) {
    std::mt19937_64 rng(17);
    std::uniform_int_distribution<int64_t> value(0, int64_t{1} << 40);
    for (int k = 0; k < 200; ++k) {
        const node::ResourceUsage u{value(rng), value(rng), value(rng), value(rng)};
        const std::string name = k % 2 ? "servo_driver" : "sim";
        for (const std::string prefix : {"", "[12.345] ", "[servo_driver] "}) {
            const auto r = node::parseResourceUsage(prefix + node::formatResourceUsage(name, u) +
                                                    (k % 3 ? "\n" : ""));
            ASSERT_TRUE(r.has_value()) << prefix << node::formatResourceUsage(name, u);
            EXPECT_EQ(r->name, name);
            EXPECT_EQ(r->usage.cpu_user_us, u.cpu_user_us);
            EXPECT_EQ(r->usage.cpu_sys_us, u.cpu_sys_us);
            EXPECT_EQ(r->usage.voluntary_switches, u.voluntary_switches);
            EXPECT_EQ(r->usage.involuntary_switches, u.involuntary_switches);
        }
    }
    const std::string good = node::formatResourceUsage("sim", {1, 2, 3, 4});
    EXPECT_TRUE(node::parseResourceUsage(good).has_value());
    EXPECT_FALSE(node::parseResourceUsage("").has_value());
    EXPECT_FALSE(node::parseResourceUsage("sim: rejected SERVO_CMD message (nan)").has_value());
    EXPECT_FALSE(node::parseResourceUsage(good.substr(0, good.size() - 2) + "x").has_value());
    EXPECT_FALSE(node::parseResourceUsage(good + " trailing").has_value());
    EXPECT_FALSE(node::parseResourceUsage(": resources at exit: cpu_user_us 1 cpu_sys_us 2 "
                                          "voluntary_switches 3 involuntary_switches 4")
                     .has_value());  // no name
    EXPECT_FALSE(node::parseResourceUsage("sim: resources at exit: cpu_user_us -1 cpu_sys_us 2 "
                                          "voluntary_switches 3 involuntary_switches 4")
                     .has_value());
}
