// S6 and S7 (step-timing paper Fig. 2–4) through the bench library, and the CLI end to end.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "stride/lipm_bench/report.hpp"
#include "stride/lipm_bench/scenarios.hpp"

namespace lb = stride::lipm_bench;

namespace {

int stepsShorterThan(const lb::SimResult& r, double after_s, double t_s) {
    int n = 0;
    for (const auto& s : r.steps) n += s.start_time_s >= after_s - 1e-9 && s.duration_s < t_s;
    return n;
}

}  // namespace

TEST(LipmBenchS6, TimingAdaptationRecoversFixedTimingFalls) {
    for (double rate : {200.0, 1000.0}) {
        const lb::S6Result r = lb::runS6(lb::s6Params(325.0, rate));
        std::printf("--- %.0f Hz\n%s\n%s\n", rate,
                    lb::formatS6Steps(r.fixed, "S6 (a) fixed timing").c_str(),
                    lb::formatS6Steps(r.adaptive, "S6 (b) location + timing adaptation").c_str());
        // (b): recovers with fast steps after the push and walks on at the nominal gait.
        EXPECT_FALSE(r.adaptive.fallen);
        EXPECT_TRUE(r.adaptive.recovered);
        EXPECT_GE(stepsShorterThan(r.adaptive, 1.4, 0.3), 1);
        EXPECT_GE(r.adaptive.steps.size(), 13u);
        EXPECT_EQ(r.adaptive.qp_failures, 0);
        // (a): the DCM diverges after the landing point hit the lateral bounds.
        EXPECT_TRUE(r.fixed.fallen);
        EXPECT_GT(r.fixed.fall_time_s, 1.5);
        EXPECT_LT(r.fixed.fall_time_s, 3.5);
        EXPECT_GE(r.fixed.steps_width_at_max, 1);
        EXPECT_GE(r.fixed.steps_width_at_min, 1);
        for (const auto& s : r.fixed.steps) EXPECT_NEAR(s.duration_s, 0.35, 1e-9);
        // Before the push both are identical and nominal.
        for (int i = 0; i < 4; ++i) {
            EXPECT_NEAR(r.adaptive.steps[i].duration_s, 0.35, 1e-9);
            EXPECT_NEAR(r.adaptive.steps[i].landing_local_m.x(), 0.35, 1e-9);
        }
    }
}

TEST(LipmBenchS6, SmallPushNeedsNoTimingChangeButStillRecovers) {
    const lb::S6Result r = lb::runS6(lb::s6Params(60.0));
    EXPECT_TRUE(r.adaptive.recovered);
    EXPECT_TRUE(r.fixed.recovered);
}

// The three-way table of Fig. 4: the adaptation, the same QP at fixed timing, and the paper's
// own baseline, the preview MPC of its reference [13] (1.6 s horizon, footsteps as variables,
// fixed timing, the same Table I bounds). The paper's claim, asserted as measured: the
// adaptation recovers larger pushes than the MPC in every direction.
TEST(LipmBenchS7, AdaptationRaisesMaxPushInEveryDirectionOverFixedTimingAndThePreviewMpc) {
    lb::S7Params p = lb::s7Params();
    p.force_tolerance_n = 2.0;
    const std::vector<lb::S7Row> rows = lb::runS7(p);
    std::printf("S7 max recoverable push (0.1 s at the start of a left-stance step, in place)\n%s",
                lb::formatS7Table(rows).c_str());
    ASSERT_EQ(rows.size(), 13u);
    for (const lb::S7Row& r : rows) {
        EXPECT_GT(r.max_force_fixed_n, 20.0) << r.angle_deg;
        EXPECT_GT(r.max_force_adaptive_n, 1.5 * r.max_force_fixed_n) << r.angle_deg;
        EXPECT_GT(r.max_force_mpc_n, 20.0) << r.angle_deg;
        EXPECT_GT(r.max_force_adaptive_n, r.max_force_mpc_n) << r.angle_deg;
    }
    // Pushes to the right (towards the swing side of a left stance) are recovered better than
    // pushes to the left, where the swing foot cannot cross the stance foot (paper, Fig. 4).
    for (int i = 0; i < 6; ++i) {
        EXPECT_GT(rows[static_cast<std::size_t>(i)].max_force_adaptive_n,
                  rows[static_cast<std::size_t>(12 - i)].max_force_adaptive_n)
            << rows[static_cast<std::size_t>(i)].angle_deg;
    }
    // The largest push is near θ = −15° (the outer corner of the feasible rectangle).
    std::size_t best = 0;
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (rows[i].max_force_adaptive_n > rows[best].max_force_adaptive_n) best = i;
    EXPECT_NEAR(rows[best].angle_deg, -15.0, 15.0);
}

TEST(LipmBenchCli, WritesCsvAndPlots) {
    const std::filesystem::path out =
        std::filesystem::path(STRIDE_BINARY_DIR) / "test_output" / "lipm_bench_cli";
    std::filesystem::remove_all(out);
    const std::string exe = std::string(STRIDE_BINARY_DIR) + "/bin/stride-lipm-bench";
    const std::string cmd = exe + " --out " + out.string() + " s6 > " + out.string() + ".log 2>&1";
    std::filesystem::create_directories(out.parent_path());
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const std::string cmd7 = exe + " --out " + out.string() +
                             " s7 --angle-step 45 --tolerance 20 >> " + out.string() + ".log 2>&1";
    ASSERT_EQ(std::system(cmd7.c_str()), 0) << cmd7;
    for (const char* f : {"s6_fixed_samples.csv", "s6_fixed_steps.csv", "s6_adaptive_samples.csv",
                          "s6_adaptive_steps.csv", "s7_max_push.csv"}) {
        EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
        EXPECT_GT(std::filesystem::file_size(out / f), 50u) << f;
    }
    if (lb::gnuplotAvailable()) {
        for (const char* f : {"s6_footprints.png", "s6_trajectories.png", "s7_max_push.png"})
            EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
    }
    // Bad arguments are rejected with a non-zero exit code.
    EXPECT_NE(std::system((exe + " s7 --angle-step 0 > /dev/null 2>&1").c_str()), 0);
}
