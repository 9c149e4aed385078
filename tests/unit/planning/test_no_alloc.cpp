// The per-cycle solves allocate nothing after the first call (fixed sizes).
// Replacing the global operator new/delete pair confuses GCC's new/delete matching analysis.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "stride/math/qp.hpp"
#include "stride/planning/step_planner.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocs{0};
}  // namespace

extern "C" {
void* __real_malloc(std::size_t);
void* __real_calloc(std::size_t, std::size_t);
void* __real_realloc(void*, std::size_t);
void* __wrap_malloc(std::size_t n) {
    if (g_counting) ++g_allocs;
    return __real_malloc(n);
}
void* __wrap_calloc(std::size_t a, std::size_t b) {
    if (g_counting) ++g_allocs;
    return __real_calloc(a, b);
}
void* __wrap_realloc(void* p, std::size_t n) {
    if (g_counting) ++g_allocs;
    return __real_realloc(p, n);
}
}

void* operator new(std::size_t n) {
    if (g_counting) ++g_allocs;
    void* p = std::malloc(n ? n : 1);
    if (!p) throw std::bad_alloc();
    return p;
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

namespace sp = stride::planning;

TEST(NoAllocation, PlannerCycleAfterWarmUp) {
    sp::DcmStepPlanner planner;
    planner.reset(0.0, stride::common::Side::kLeft, {0.0, 0.1}, {-0.35, -0.1}, 0.0, {1.0, 0.0});
    // Warm-up cycle sizes every workspace.
    planner.update(0.0, {0.15, 0.05}, {1.0, 0.0});
    g_allocs = 0;
    g_counting = true;
    for (int k = 1; k < 60; ++k) {
        // Changing disturbances move the active sets.
        const double t = 0.005 * k;
        planner.update(t, {0.15 + 0.01 * k, 0.05 - 0.008 * k}, {1.0, 0.0});
    }
    g_counting = false;
    EXPECT_EQ(g_allocs.load(), 0);
}

TEST(NoAllocation, DenseQpRepeatedSolve) {
    stride::math::QpProblem p;
    p.resize(6, 1, 4);
    p.H = Eigen::MatrixXd::Identity(6, 6) * 2;
    p.g.setLinSpaced(6, -3, 3);
    p.A_eq.row(0).setOnes();
    p.b_eq[0] = 1;
    p.A_in.setRandom();
    p.ub_in.setConstant(0.1);
    p.lb.setConstant(-0.5);
    p.ub.setConstant(0.5);
    stride::math::DenseQpSolver solver;
    stride::math::QpResult r;
    ASSERT_EQ(solver.solve(p, r), stride::math::QpStatus::kOptimal);
    stride::math::QpActiveSet warm = r.active_set;
    warm.reserve(16);
    g_allocs = 0;
    g_counting = true;
    for (int k = 0; k < 100; ++k) {
        p.g[0] = -3 + 0.05 * k;
        solver.solve(p, warm, r);
        warm = r.active_set;  // copy within capacity
    }
    g_counting = false;
    EXPECT_EQ(g_allocs.load(), 0);
}
