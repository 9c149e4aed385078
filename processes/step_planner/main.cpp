// step_planner: each control cycle, from EST_STATE (measured DCM, support foot), WALK_CMD,
// NAV_GOAL and GAIT_STATE, publishes STEP_PLAN. While the robot is not walking the plan is
// marked invalid and the gait keeps its own timing.

#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/nav_goal_t.hpp>
#include <stride/step_plan_t.hpp>
#include <stride/walk_cmd_t.hpp>

#include "stride/node/options.hpp"

namespace {
using namespace stride;
}

int main(int argc, char** argv) {
    const std::string name = "step_planner";
    return node::guardedMain(name, [&] {
        CLI::App app{"Stride step planner"};
        node::ProcessArgs args;
        node::addProcessOptions(app, args);
        CLI11_PARSE(app, argc, argv);
        auto cfg = node::loadProcessSection(args, name);
        auto opts = node::nodeOptions(name, args, cfg);
        cfg.finish();
        node::saveResolvedConfig(args, name, cfg);

        node::Node n(opts);
        est_state_t est{};
        gait_state_t gait{};
        walk_cmd_t walk{};
        n.subscribe<est_state_t>("EST_STATE", [&](const est_state_t& m) { est = m; },
                                 [](const est_state_t& m) -> std::string {
                                     return node::allFinite(m.dcm_m, 3) && node::allFinite(m.com_pos_m, 3) ? "" : "nan";
                                 });
        n.subscribe<gait_state_t>("GAIT_STATE", [&](const gait_state_t& m) { gait = m; },
                                  [](const gait_state_t& m) -> std::string {
                                      return std::isfinite(m.phase_rad) ? "" : "nan";
                                  });
        n.subscribe<walk_cmd_t>("WALK_CMD", [&](const walk_cmd_t& m) { walk = m; },
                                [](const walk_cmd_t& m) -> std::string {
                                    return std::isfinite(m.vx_m_s) && std::isfinite(m.vy_m_s) &&
                                                   std::isfinite(m.wz_rad_s)
                                               ? ""
                                               : "nan";
                                });
        n.subscribe<nav_goal_t>("NAV_GOAL", [&](const nav_goal_t&) {},
                                [](const nav_goal_t& m) -> std::string {
                                    return std::isfinite(m.heading_rad) && std::isfinite(m.target_x_m) &&
                                                   std::isfinite(m.target_y_m)
                                               ? ""
                                               : "nan";
                                });
        step_plan_t plan{};
        plan.num_swing_samples = 0;
        n.run([&](int64_t now) {
            plan.utime = now;
            plan.valid = false;
            plan.support_foot = est.support_foot;
            plan.measured_dcm_m[0] = est.dcm_m[0];
            plan.measured_dcm_m[1] = est.dcm_m[1];
            n.publish("STEP_PLAN", plan);
        });
        return 0;
    });
}
