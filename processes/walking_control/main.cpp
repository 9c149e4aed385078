// walking_control: the gait. Reads EST_STATE, WALK_CMD (and STEP_PLAN, unused by the CPG); writes
// JOINT_CMD and GAIT_STATE. A thin adapter around stride::gait::Cpg (fused-angle paper §III-C):
// WALK_CMD (m/s, rad/s) -> dimensionless gait command -> CPG joint pose; joint velocities and
// accelerations by differentiating the commanded pose; feed-forward torques from the single
// support models weighted by the CPG's support coefficients (§III-A). The fused angle feedback
// pipeline (§V) is wired but off unless walking_control.feedback.enabled. With
// walking_control.step_plan.enabled the gait walks on the step planner's adapted steps
// (stride::planning::StepPlanFollower: planned touchdown time -> phase rate, planned landing ->
// step size offset), as the fused-angle paper did with its capture steps; with step_plan.turning
// the gait also turns by the plan's per-step yaw change (STEP_PLAN.landing_yaw_rad over the
// nominal step duration replaces WALK_CMD.wz_rad_s while the plan is followed), so the heading
// the planner plans (and steers, NAV_GOAL) is the heading walked.

#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/joint_cmd_t.hpp>
#include <stride/step_plan_t.hpp>
#include <stride/walk_cmd_t.hpp>

#include <memory>

#include "feedback_config.hpp"
#include "hzd_control.hpp"
#include "pd_gravity.hpp"
#include "stride/gait/cpg.hpp"
#include "stride/gait/feedback_pipeline.hpp"
#include "stride/model/feed_forward_torques.hpp"
#include "stride/model/kid_robot.hpp"
#include "stride/node/options.hpp"
#include "stride/node/robot_info.hpp"
#include "stride/planning/step_plan_follower.hpp"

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
        !node::allFinite(m.landing_pos_m, 2) || !node::allFinite(m.dcm_offset_m, 2) ||
        !std::isfinite(m.landing_yaw_rad) || !std::isfinite(m.nominal_step_duration_s))
        return "nan";
    if (std::abs(m.landing_yaw_rad) > 3.2) return "range";
    return "";
}

double rd(const common::Config& c, const std::string& k, double v, double lo, double hi) {
    return c.getInRange(k, v, lo, hi);
}

gait::CpgParams cpgParams(const common::Config& c) {
    gait::CpgParams p;
    auto h = c.optionalSection("halt_pose");
    auto& hp = p.halt;
    hp.leg_extension = rd(h, "leg_extension", hp.leg_extension, -0.1, 0.5);
    hp.leg_angle_x_rad = rd(h, "leg_angle_x_rad", hp.leg_angle_x_rad, -0.3, 0.5);
    hp.leg_angle_y_rad = rd(h, "leg_angle_y_rad", hp.leg_angle_y_rad, -0.5, 0.5);
    hp.leg_angle_z_rad = rd(h, "leg_angle_z_rad", hp.leg_angle_z_rad, -0.5, 0.5);
    hp.foot_angle_x_rad = rd(h, "foot_angle_x_rad", hp.foot_angle_x_rad, -0.3, 0.3);
    hp.foot_angle_y_rad = rd(h, "foot_angle_y_rad", hp.foot_angle_y_rad, -0.3, 0.3);
    hp.arm_extension = rd(h, "arm_extension", hp.arm_extension, 0.0, 0.8);
    hp.arm_angle_x_rad = rd(h, "arm_angle_x_rad", hp.arm_angle_x_rad, -0.5, 1.0);
    hp.arm_angle_y_rad = rd(h, "arm_angle_y_rad", hp.arm_angle_y_rad, -1.0, 1.0);
    hp.leg_angle_x_bias_rad = rd(h, "leg_angle_x_bias_rad", hp.leg_angle_x_bias_rad, -0.2, 0.2);
    hp.foot_angle_x_bias_rad = rd(h, "foot_angle_x_bias_rad", hp.foot_angle_x_bias_rad, -0.2, 0.2);
    auto cc = c.optionalSection("compliance");
    const auto leg = cc.getVector("leg", 6, {p.compliance.leg.begin(), p.compliance.leg.end()});
    const auto arm = cc.getVector("arm", 3, {p.compliance.arm.begin(), p.compliance.arm.end()});
    for (int i = 0; i < 6; ++i) p.compliance.leg[i] = std::clamp(leg[i], 0.0, 1.0);
    for (int i = 0; i < 3; ++i) p.compliance.arm[i] = std::clamp(arm[i], 0.0, 1.0);

    p.frequency_steps_s = rd(c, "frequency_steps_s", p.frequency_steps_s, 0.2, 4.0);
    p.double_support_rad = rd(c, "double_support_rad", p.double_support_rad, 0.0, 2.0);
    p.step_height = rd(c, "step_height", p.step_height, 0.0, 0.3);
    p.step_height_grad_x = rd(c, "step_height_grad_x", p.step_height_grad_x, 0.0, 0.3);
    p.step_height_grad_y = rd(c, "step_height_grad_y", p.step_height_grad_y, 0.0, 0.3);
    p.foot_lift_trim_rad = rd(c, "foot_lift_trim_rad", p.foot_lift_trim_rad, -0.3, 0.3);
    p.hip_angle_extension_compensation =
        c.get<bool>("hip_angle_extension_compensation", p.hip_angle_extension_compensation);
    p.sag_swing_grad_fwd_rad = rd(c, "sag_swing_grad_fwd_rad", p.sag_swing_grad_fwd_rad, 0.0, 0.6);
    p.sag_swing_grad_bwd_rad = rd(c, "sag_swing_grad_bwd_rad", p.sag_swing_grad_bwd_rad, 0.0, 0.6);
    p.lat_swing_grad_rad = rd(c, "lat_swing_grad_rad", p.lat_swing_grad_rad, 0.0, 0.5);
    p.rot_swing_grad_rad = rd(c, "rot_swing_grad_rad", p.rot_swing_grad_rad, 0.0, 0.8);
    p.sag_swing_phase_offset_rad =
        rd(c, "sag_swing_phase_offset_rad", p.sag_swing_phase_offset_rad, -1.0, 1.0);
    p.hip_swing_rad = rd(c, "hip_swing_rad", p.hip_swing_rad, 0.0, 0.3);
    p.hip_swing_grad_y_rad = rd(c, "hip_swing_grad_y_rad", p.hip_swing_grad_y_rad, 0.0, 0.3);
    p.hip_swing_phase_offset_rad =
        rd(c, "hip_swing_phase_offset_rad", p.hip_swing_phase_offset_rad, -1.5, 1.5);
    p.arm_swing_grad_rad = rd(c, "arm_swing_grad_rad", p.arm_swing_grad_rad, 0.0, 1.0);
    p.lean_grad_fwd_rad = rd(c, "lean_grad_fwd_rad", p.lean_grad_fwd_rad, -0.3, 0.3);
    p.lean_grad_bwd_rad = rd(c, "lean_grad_bwd_rad", p.lean_grad_bwd_rad, -0.3, 0.3);
    p.lean_acc_grad_x_rad_s = rd(c, "lean_acc_grad_x_rad_s", p.lean_acc_grad_x_rad_s, -1.0, 1.0);
    p.lean_acc_grad_y_rad_s = rd(c, "lean_acc_grad_y_rad_s", p.lean_acc_grad_y_rad_s, -1.0, 1.0);
    p.lean_acc_time_constant_s =
        rd(c, "lean_acc_time_constant_s", p.lean_acc_time_constant_s, 0.0, 2.0);
    p.start_blend_phase_rad = rd(c, "start_blend_phase_rad", p.start_blend_phase_rad, 0.1, 20.0);
    p.stop_blend_phase_rad = rd(c, "stop_blend_phase_rad", p.stop_blend_phase_rad, 0.1, 20.0);
    p.stopping_gcv_norm = rd(c, "stopping_gcv_norm", p.stopping_gcv_norm, 0.0, 0.5);
    auto g = c.optionalSection("command");
    auto& gl = p.command;
    gl.max_norm = rd(g, "max_norm", gl.max_norm, 0.0, 2.0);
    gl.max_acc_x_per_s = rd(g, "max_acc_x_per_s", gl.max_acc_x_per_s, 1e-3, 10.0);
    gl.max_acc_y_per_s = rd(g, "max_acc_y_per_s", gl.max_acc_y_per_s, 1e-3, 10.0);
    gl.max_acc_z_per_s = rd(g, "max_acc_z_per_s", gl.max_acc_z_per_s, 1e-3, 10.0);
    gl.max_jerk_per_s2 = rd(g, "max_jerk_per_s2", gl.max_jerk_per_s2, 1e-3, 1e3);
    gl.decel_to_accel_ratio = rd(g, "decel_to_accel_ratio", gl.decel_to_accel_ratio, 0.1, 10.0);
    return p;
}

planning::StepPlanFollowerParams stepPlanParams(const common::Config& c, const gait::CpgParams& cpg,
                                                const gait::MetricCommandMapParams& map) {
    planning::StepPlanFollowerParams p;
    p.timing_enabled = c.get<bool>("timing", p.timing_enabled);
    p.location_enabled = c.get<bool>("location", p.location_enabled);
    p.supersedes_timing_feedback =
        c.get<bool>("supersedes_timing_feedback", p.supersedes_timing_feedback);
    p.nominal_frequency_steps_s = cpg.frequency_steps_s;
    p.max_offset = rd(c, "max_step_offset", p.max_offset, 0.0, 2.0);
    p.max_offset_rate_per_s =
        rd(c, "max_step_offset_rate_per_s", p.max_offset_rate_per_s, 0.01, 100.0);
    p.max_plan_age_s = rd(c, "max_plan_age_s", p.max_plan_age_s, 0.001, 1.0);
    auto& k = p.coupling;
    k.min_frequency_steps_s = rd(c, "min_frequency_steps_s", k.min_frequency_steps_s, 0.1, 10.0);
    k.max_frequency_steps_s = rd(c, "max_frequency_steps_s", k.max_frequency_steps_s, 0.1, 10.0);
    // The step a unit gait command makes at the nominal rate (the calibrated command map).
    k.forward_step_per_unit_m = map.max_forward_m_s / cpg.frequency_steps_s;
    k.backward_step_per_unit_m = map.max_backward_m_s / cpg.frequency_steps_s;
    k.sideways_step_per_unit_m = map.max_sideways_m_s / cpg.frequency_steps_s;
    return p;
}

gait::MetricCommandMapParams mapParams(const common::Config& c) {
    gait::MetricCommandMapParams m;
    m.max_forward_m_s = rd(c, "max_forward_m_s", m.max_forward_m_s, 0.01, 2.0);
    m.max_backward_m_s = rd(c, "max_backward_m_s", m.max_backward_m_s, 0.01, 2.0);
    m.max_sideways_m_s = rd(c, "max_sideways_m_s", m.max_sideways_m_s, 0.01, 2.0);
    m.max_turn_rad_s = rd(c, "max_turn_rad_s", m.max_turn_rad_s, 0.01, 5.0);
    return m;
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
        const std::string controller = cfg.get<std::string>("controller", "cpg");
        const bool hzd_law = controller == "zmp" || controller == "classical";  // hzd_control.hpp
        if (controller != "cpg" && controller != "halt" && controller != "pd_gravity" && !hzd_law)
            throw common::ConfigError("walking_control.controller: unknown controller '" +
                                      controller + "' (cpg, halt, pd_gravity, zmp, classical)");
        const bool use_feedforward = cfg.get<bool>("use_feedforward", true);
        const bool ff_torques = cfg.get<bool>("feedforward_torques", true);
        const double startup_blend_s = cfg.getInRange("startup_blend_s", 1.0, 0.0, 10.0);
        const double command_timeout_s = cfg.getInRange("command_timeout_s", 0.5, 0.01, 60.0);
        const double acc_filter_s = cfg.getInRange("acceleration_filter_s", 0.02, 0.0, 1.0);
        const gait::CpgParams cpg_params = cpgParams(cfg.optionalSection("cpg"));
        const gait::MetricCommandMapParams map = mapParams(cfg.optionalSection("command_map"));
        auto fbc = cfg.optionalSection("feedback");
        const bool feedback_enabled = fbc.get<bool>("enabled", false);
        const gait::FusedAngleFeedbackParams feedback_params = walking_control::feedbackParams(fbc);
        const auto spc = cfg.optionalSection("step_plan");
        const bool step_plan_enabled = spc.get<bool>("enabled", false);
        const bool step_plan_turning = spc.get<bool>("turning", true);
        planning::StepPlanFollower step_follower(stepPlanParams(spc, cpg_params, map));
        const auto pd_gravity =
            walking_control::pdGravitySettings(cfg.optionalSection("pd_gravity"));
        const auto hzd = walking_control::hzdControlSettings(cfg.optionalSection("hzd"));
        cfg.finish();
        node::saveResolvedConfig(args, name, cfg);
        if (hzd_law)
            return walking_control::runHzdControl(opts, robot, walking_control::hzdLaw(controller),
                                                  hzd);
        // Torque-controlled robots (the adult biped): the PD + gravity hold (pd_gravity.hpp).
        if (controller == "pd_gravity")
            return walking_control::runPdGravity(opts, robot, pd_gravity);

        const auto model = model::RobotModel::fromUrdfFile(robot.urdf_path, model::kidJointOrder());
        model::LegKinematicsParams lp;
        lp.foot_link = "left_foot";
        const auto kin_l =
            model::LegKinematics::fromModel(model, model::LegJointNames::withPrefix("left_"), lp);
        lp.foot_link = "right_foot";
        const auto kin_r =
            model::LegKinematics::fromModel(model, model::LegJointNames::withPrefix("right_"), lp);
        const model::FeedForwardTorques ff(model);
        gait::Cpg cpg(cpg_params, kin_l, kin_r);

        const int nj = static_cast<int>(robot.joint_names.size());
        if (nj != 18 || model.numDofs() != 18)
            throw common::ConfigError("walking_control: expected the kid robot's 18 joints, got " +
                                      std::to_string(nj));
        // Canonical order = kidJointOrder(); robot.yaml must agree.
        if (robot.joint_names != model::kidJointOrder())
            throw common::ConfigError(
                "walking_control: robot.yaml joint order differs from the kid order");

        node::Node n(opts);
        const double dt = static_cast<double>(n.periodUs()) * 1e-6;
        gait::FusedAngleFeedback feedback(feedback_params, dt);

        est_state_t est{};
        bool have_est = false;
        walk_cmd_t walk{};
        int64_t walk_rx_us = -1;
        n.subscribe<est_state_t>(
            "EST_STATE",
            [&](const est_state_t& m) {
                est = m;
                have_est = true;
            },
            checkEst);
        n.subscribe<walk_cmd_t>(
            "WALK_CMD",
            [&](const walk_cmd_t& m) {
                walk = m;
                walk_rx_us = n.nowUs();
            },
            checkWalk);
        step_plan_t plan{};
        bool have_plan = false;
        n.subscribe<step_plan_t>(
            "STEP_PLAN",
            [&](const step_plan_t& m) {
                plan = m;
                have_plan = true;
            },
            checkPlan);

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
        cmd.use_feedforward = use_feedforward;
        cmd.mode = joint_cmd_t::MODE_POSITION;
        cmd.stiffness_nm_rad.assign(nj, 0.0);
        cmd.damping_nm_s_rad.assign(nj, 0.0);

        Eigen::VectorXd q0(nj);
        for (int i = 0; i < nj; ++i) q0[i] = robot.halt_positions_rad[i];
        const auto start_pose = gait::JointPose::fromVector(q0);
        const auto comp = cpg_params.compliance.toArray();
        Eigen::VectorXd q_prev = q0, qd_prev = Eigen::VectorXd::Zero(nj),
                        qdd = Eigen::VectorXd::Zero(nj);
        Eigen::VectorXd tau(nj), sc(2);
        int64_t t_start = -1, t_prev = -1;
        std::vector<std::string> action_names;
        for (std::size_t k = 0; k < gait::kCorrectiveActions; ++k)
            action_names.emplace_back(gait::name(static_cast<gait::CorrectiveAction>(k)));

        gait_state_t gs{};
        gs.controller = controller;
        n.run([&](int64_t now) {
            if (t_start < 0) t_start = now;
            const double step_dt = t_prev < 0 ? dt : std::max(1e-6, (now - t_prev) * 1e-6);
            t_prev = now;
            const double since = (now - t_start) * 1e-6;
            // A stale command (no WALK_CMD for command_timeout_s) stops the gait.
            const bool fresh = walk_rx_us >= 0 && (now - walk_rx_us) * 1e-6 <= command_timeout_s;
            const bool want = controller == "cpg" && fresh && walk.walk && since >= startup_blend_s;
            // The planned turn while the plan is followed (last cycle's follower state: the
            // plan's yaw is per step, a cycle's lag does not matter).
            const bool plan_turns = step_plan_enabled && step_plan_turning && have_plan &&
                                    plan.valid && step_follower.output().following &&
                                    plan.nominal_step_duration_s > 1e-3;
            const double wz =
                plan_turns ? plan.landing_yaw_rad / plan.nominal_step_duration_s : walk.wz_rad_s;
            const auto target = gait::toGaitCommand(walk.vx_m_s, walk.vy_m_s, wz, map);

            gait::CpgFeedbackInput fb;
            if (feedback_enabled && have_est) {
                gait::FusedAngleFeedbackInput in;
                in.t_s = est.utime * 1e-6;
                in.dt_s = step_dt;
                in.fused_roll_rad = est.fused_roll_rad;
                in.fused_pitch_rad = est.fused_pitch_rad;
                in.gait_phase_rad = cpg.output().phase_rad;
                in.gcv_x = cpg.output().gcv.x;
                in.nominal_frequency_steps_s = cpg_params.frequency_steps_s;
                in.walking = cpg.output().walking;
                in.steady_walking = cpg.output().state == gait::CpgState::Walking;
                in.gait_lean_pitch_rad = cpg.output().lean_pitch_rad;
                const auto& o = feedback.update(in);
                fb.offsets = o.pose_offsets;
                fb.support_fade_left = o.support_fade_left;
                fb.support_fade_right = o.support_fade_right;
                fb.frequency_delta_steps_s = o.timing.frequency_delta_steps_s;
                fb.virtual_slope = o.virtual_slope;
            }
            if (step_plan_enabled) {
                planning::StepPlanInput in;
                in.step.valid = have_plan && plan.valid;
                in.step.stance =
                    plan.support_foot == 0 ? planning::Foot::kLeft : planning::Foot::kRight;
                in.step.time_to_touchdown_s = plan.time_to_touchdown_s;
                in.step.plan_age_s = (now - plan.utime) * 1e-6;
                in.step.landing_m = {plan.landing_pos_m[0], plan.landing_pos_m[1]};
                in.nominal_landing_m = {plan.nominal_landing_pos_m[0],
                                        plan.nominal_landing_pos_m[1]};
                const auto& so =
                    step_follower.update(step_dt, in, cpg.output().phase_rad,
                                         cpg.output().state == gait::CpgState::Walking);
                fb.frequency_delta_steps_s =
                    step_follower.phaseRateDelta(fb.frequency_delta_steps_s);
                fb.step_gcv_offset.x = so.step_offset.x();
                fb.step_gcv_offset.y = so.step_offset.y();
            }
            const auto& out = cpg.update(want, target, step_dt, fb);
            // Power-on pose (robot.yaml) -> the gait's halt pose over startup_blend_s.
            const double sb = startup_blend_s > 0.0 ? since / startup_blend_s : 1.0;
            const Eigen::VectorXd q = sb >= 1.0
                                          ? out.joint.toVector()
                                          : gait::blendJoint(start_pose, out.joint, sb).toVector();
            const Eigen::VectorXd qd = (q - q_prev) / step_dt;
            const double a = acc_filter_s > 0.0 ? step_dt / (acc_filter_s + step_dt) : 1.0;
            qdd += a * ((qd - qd_prev) / step_dt - qdd);
            q_prev = q;
            qd_prev = qd;
            sc << out.support_coeff_left, out.support_coeff_right;
            if (ff_torques)
                ff.compute(q, qd, qdd, sc, tau);
            else
                tau.setZero();
            for (int i = 0; i < nj; ++i) {
                cmd.position_rad[i] = q[i];
                cmd.velocity_rad_s[i] = qd[i];
                cmd.acceleration_rad_s2[i] = qdd[i];
                cmd.feedforward_torque_nm[i] = tau[i];
                cmd.compliance[i] =
                    sb >= 1.0 ? comp[i]
                              : robot.halt_compliance[i] +
                                    gait::smoothstep(sb) * (comp[i] - robot.halt_compliance[i]);
            }
            cmd.support_coeff_left = out.support_coeff_left;
            cmd.support_coeff_right = out.support_coeff_right;
            cmd.utime = now;
            cmd.source_utime = have_est ? est.source_utime : 0;
            n.publish("JOINT_CMD", cmd);

            gs.utime = now;
            gs.walking = out.walking;
            gs.phase_rad = out.phase_rad;
            gs.gait_frequency_hz = out.frequency_steps_s;
            gs.support_foot = static_cast<int8_t>(out.support_foot);
            gs.support_coeff_left = out.support_coeff_left;
            gs.support_coeff_right = out.support_coeff_right;
            gs.gait_cmd[0] = out.gcv.x;
            gs.gait_cmd[1] = out.gcv.y;
            gs.gait_cmd[2] = out.gcv.z;
            if (feedback_enabled) {
                const auto& o = feedback.output();
                gs.fused_dev_rad[0] = o.deviation.roll_rad;
                gs.fused_dev_rad[1] = o.deviation.pitch_rad;
                gs.p_feed[0] = o.e.p.lat;
                gs.p_feed[1] = o.e.p.sag;
                gs.d_feed[0] = o.e.d.lat;
                gs.d_feed[1] = o.e.d.sag;
                gs.i_feed[0] = o.e.i.lat;
                gs.i_feed[1] = o.e.i.sag;
                gs.num_actions = static_cast<int32_t>(gait::kCorrectiveActions);
                gs.action_name = action_names;
                gs.action_value.assign(o.actions.u.begin(), o.actions.u.end());
                gs.timing_freq_delta_hz = o.timing.frequency_delta_steps_s;
                gs.virtual_slope_height_m = o.virtual_slope.height_gradient_m;
            } else {
                gs.num_actions = 0;
            }
            const auto& so = step_follower.output();
            gs.following_step_plan = step_plan_enabled && so.following;
            gs.step_plan_status = static_cast<int8_t>(so.status);
            gs.step_freq_delta_hz = step_plan_enabled ? so.frequency_delta_steps_s : 0.0;
            gs.step_gcv_offset[0] = step_plan_enabled ? so.step_offset.x() : 0.0;
            gs.step_gcv_offset[1] = step_plan_enabled ? so.step_offset.y() : 0.0;
            n.publish("GAIT_STATE", gs);
        });
        return 0;
    });
}
