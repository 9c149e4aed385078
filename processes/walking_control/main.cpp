// walking_control: the gait. Reads EST_STATE, STEP_PLAN, WALK_CMD; writes JOINT_CMD and
// GAIT_STATE. Until a gait controller is configured it commands the halt (standing) pose.

#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/joint_cmd_t.hpp>
#include <stride/step_plan_t.hpp>
#include <stride/walk_cmd_t.hpp>

#include "stride/node/options.hpp"
#include "stride/node/robot_info.hpp"

namespace {

using namespace stride;

std::string checkEst(const est_state_t& m) {
    if (!node::allFinite(m.quat_wxyz, 4) || !node::allFinite(m.com_pos_m, 3) ||
        !node::allFinite(m.com_vel_m_s, 3) || !node::allFinite(m.dcm_m, 3) ||
        !std::isfinite(m.fused_pitch_rad) || !std::isfinite(m.fused_roll_rad))
        return "nan";
    return "";
}

std::string checkWalk(const walk_cmd_t& m) {
    if (!std::isfinite(m.vx_m_s) || !std::isfinite(m.vy_m_s) || !std::isfinite(m.wz_rad_s))
        return "nan";
    if (std::abs(m.vx_m_s) > 2.0 || std::abs(m.vy_m_s) > 2.0 || std::abs(m.wz_rad_s) > 5.0)
        return "range";
    return "";
}

std::string checkPlan(const step_plan_t& m) {
    if (!std::isfinite(m.step_duration_s) || !std::isfinite(m.time_to_touchdown_s) ||
        !node::allFinite(m.landing_pos_m, 2) || !node::allFinite(m.dcm_offset_m, 2))
        return "nan";
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    const std::string name = "walking_control";
    return node::guardedMain(name, [&] {
        CLI::App app{"Stride walking control"};
        node::ProcessArgs args;
        node::addProcessOptions(app, args);
        CLI11_PARSE(app, argc, argv);
        auto cfg = node::loadProcessSection(args, name);
        auto opts = node::nodeOptions(name, args, cfg);
        auto robot = node::loadRobotInfo(args.robot_dir);
        cfg.finish();
        node::saveResolvedConfig(args, name, cfg);

        node::Node n(opts);
        est_state_t est{};
        bool have_est = false;
        walk_cmd_t walk{};
        n.subscribe<est_state_t>("EST_STATE", [&](const est_state_t& m) { est = m; have_est = true; }, checkEst);
        n.subscribe<walk_cmd_t>("WALK_CMD", [&](const walk_cmd_t& m) { walk = m; }, checkWalk);
        n.subscribe<step_plan_t>("STEP_PLAN", [&](const step_plan_t&) {}, checkPlan);

        const int nj = static_cast<int>(robot.joint_names.size());
        joint_cmd_t cmd{};
        cmd.num_joints = nj;
        cmd.name = robot.joint_names;
        cmd.position_rad = robot.halt_positions_rad;
        cmd.velocity_rad_s.assign(nj, 0.0);
        cmd.acceleration_rad_s2.assign(nj, 0.0);
        cmd.feedforward_torque_nm.assign(nj, 0.0);
        cmd.compliance = robot.halt_compliance;
        cmd.support_coeff_left = 0.5;
        cmd.support_coeff_right = 0.5;
        cmd.use_feedforward = false;

        gait_state_t gs{};
        gs.controller = "halt";
        gs.num_actions = 0;
        n.run([&](int64_t now) {
            cmd.utime = now;
            cmd.source_utime = have_est ? est.source_utime : 0;
            n.publish("JOINT_CMD", cmd);
            gs.utime = now;
            gs.walking = false;
            gs.support_coeff_left = cmd.support_coeff_left;
            gs.support_coeff_right = cmd.support_coeff_right;
            n.publish("GAIT_STATE", gs);
        });
        return 0;
    });
}
