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

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "feedback_config.hpp"
#include "pd_gravity.hpp"
#include "stride/gait/cpg.hpp"
#include "stride/gait/feedback_pipeline.hpp"
#include "stride/model/feed_forward_torques.hpp"
#include "stride/model/kid_robot.hpp"
#include "stride/node/options.hpp"
#include "stride/node/robot_info.hpp"
#include "stride/planning/step_plan_follower.hpp"
#include "walking_control.hpp"

namespace stride::walking_control {

namespace {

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

// walking_control's settings for the CPG (controllers cpg and halt).
struct CpgControlSettings {
    bool walk_enabled = true;  // false: controller `halt`, the CPG never walks
    bool use_feedforward = true;
    bool feedforward_torques = true;
    double startup_blend_s = 1.0;
    double command_timeout_s = 0.5;
    double acceleration_filter_s = 0.02;
    gait::CpgParams cpg;
    gait::MetricCommandMapParams map;
    bool feedback_enabled = false;
    gait::FusedAngleFeedbackParams feedback;
    bool step_plan_enabled = false;
    bool step_plan_turning = true;
    planning::StepPlanFollowerParams step_plan;
};

// The kid robot's model and leg kinematics, shared (read-only) by the CPG processes built.
struct KidModels {
    model::RobotModel model;
    model::LegKinematics left;
    model::LegKinematics right;
};

std::shared_ptr<const KidModels> loadKidModels(const node::RobotInfo& robot) {
    auto model = model::RobotModel::fromUrdfFile(robot.urdf_path, model::kidJointOrder());
    model::LegKinematicsParams lp;
    lp.foot_link = "left_foot";
    auto kin_l =
        model::LegKinematics::fromModel(model, model::LegJointNames::withPrefix("left_"), lp);
    lp.foot_link = "right_foot";
    auto kin_r =
        model::LegKinematics::fromModel(model, model::LegJointNames::withPrefix("right_"), lp);
    const int nj = static_cast<int>(robot.joint_names.size());
    if (nj != 18 || model.numDofs() != 18)
        throw common::ConfigError("walking_control: expected the kid robot's 18 joints, got " +
                                  std::to_string(nj));
    // Canonical order = kidJointOrder(); robot.yaml must agree.
    if (robot.joint_names != model::kidJointOrder())
        throw common::ConfigError(
            "walking_control: robot.yaml joint order differs from the kid order");
    return std::make_shared<const KidModels>(
        KidModels{std::move(model), std::move(kin_l), std::move(kin_r)});
}

// Controllers `cpg` and `halt`: the CPG's joint pose, differentiated, with feed-forward torques.
class CpgControl : public node::Process {
  public:
    CpgControl(node::Node& n, node::RobotInfo robot, CpgControlSettings settings,
               std::shared_ptr<const KidModels> models, std::string controller)
        : node_(n),
          robot_(std::move(robot)),
          s_(std::move(settings)),
          models_(std::move(models)),
          ff_(models_->model),
          cpg_(s_.cpg, models_->left, models_->right),
          dt_(static_cast<double>(n.periodUs()) * 1e-6),
          feedback_(s_.feedback, dt_),
          step_follower_(s_.step_plan),
          nj_(static_cast<int>(robot_.joint_names.size())) {
        n.subscribe<est_state_t>(
            "EST_STATE",
            [this](const est_state_t& m) {
                est_ = m;
                have_est_ = true;
            },
            checkEst);
        n.subscribe<walk_cmd_t>(
            "WALK_CMD",
            [this](const walk_cmd_t& m) {
                walk_ = m;
                walk_rx_us_ = node_.nowUs();
            },
            checkWalk);
        n.subscribe<step_plan_t>(
            "STEP_PLAN",
            [this](const step_plan_t& m) {
                plan_ = m;
                have_plan_ = true;
            },
            checkPlan);
        const int nj = nj_;
        cmd_.num_joints = nj;
        cmd_.name = robot_.joint_names;
        cmd_.position_rad = robot_.halt_positions_rad;
        cmd_.velocity_rad_s.assign(nj, 0.0);
        cmd_.acceleration_rad_s2.assign(nj, 0.0);
        cmd_.feedforward_torque_nm.assign(nj, 0.0);
        cmd_.compliance = robot_.halt_compliance;
        cmd_.support_coeff_left = 0.5;
        cmd_.support_coeff_right = 0.5;
        cmd_.use_feedforward = s_.use_feedforward;
        cmd_.mode = joint_cmd_t::MODE_POSITION;
        cmd_.stiffness_nm_rad.assign(nj, 0.0);
        cmd_.damping_nm_s_rad.assign(nj, 0.0);

        Eigen::VectorXd q0(nj);
        for (int i = 0; i < nj; ++i) q0[i] = robot_.halt_positions_rad[i];
        start_pose_ = gait::JointPose::fromVector(q0);
        comp_ = s_.cpg.compliance.toArray();
        q_prev_ = q0;
        qd_prev_ = Eigen::VectorXd::Zero(nj);
        qdd_ = Eigen::VectorXd::Zero(nj);
        tau_.resize(nj);
        sc_.resize(2);
        for (std::size_t k = 0; k < gait::kCorrectiveActions; ++k)
            action_names_.emplace_back(gait::name(static_cast<gait::CorrectiveAction>(k)));
        gs_.controller = std::move(controller);
    }

    void tick(int64_t now) override {
        if (t_start_ < 0) t_start_ = now;
        const double step_dt = t_prev_ < 0 ? dt_ : std::max(1e-6, (now - t_prev_) * 1e-6);
        t_prev_ = now;
        const double since = (now - t_start_) * 1e-6;
        // A stale command (no WALK_CMD for command_timeout_s) stops the gait.
        const bool fresh = walk_rx_us_ >= 0 && (now - walk_rx_us_) * 1e-6 <= s_.command_timeout_s;
        const bool want = s_.walk_enabled && fresh && walk_.walk && since >= s_.startup_blend_s;
        // The planned turn while the plan is followed (last cycle's follower state: the
        // plan's yaw is per step, a cycle's lag does not matter).
        const bool plan_turns = s_.step_plan_enabled && s_.step_plan_turning && have_plan_ &&
                                plan_.valid && step_follower_.output().following &&
                                plan_.nominal_step_duration_s > 1e-3;
        const double wz =
            plan_turns ? plan_.landing_yaw_rad / plan_.nominal_step_duration_s : walk_.wz_rad_s;
        const auto target = gait::toGaitCommand(walk_.vx_m_s, walk_.vy_m_s, wz, s_.map);

        gait::CpgFeedbackInput fb;
        if (s_.feedback_enabled && have_est_) {
            gait::FusedAngleFeedbackInput in;
            in.t_s = est_.utime * 1e-6;
            in.dt_s = step_dt;
            in.fused_roll_rad = est_.fused_roll_rad;
            in.fused_pitch_rad = est_.fused_pitch_rad;
            in.gait_phase_rad = cpg_.output().phase_rad;
            in.gcv_x = cpg_.output().gcv.x;
            in.nominal_frequency_steps_s = s_.cpg.frequency_steps_s;
            in.walking = cpg_.output().walking;
            in.steady_walking = cpg_.output().state == gait::CpgState::Walking;
            in.gait_lean_pitch_rad = cpg_.output().lean_pitch_rad;
            const auto& o = feedback_.update(in);
            fb.offsets = o.pose_offsets;
            fb.support_fade_left = o.support_fade_left;
            fb.support_fade_right = o.support_fade_right;
            fb.frequency_delta_steps_s = o.timing.frequency_delta_steps_s;
            fb.virtual_slope = o.virtual_slope;
        }
        if (s_.step_plan_enabled) {
            planning::StepPlanInput in;
            in.step.valid = have_plan_ && plan_.valid;
            in.step.stance =
                plan_.support_foot == 0 ? planning::Foot::kLeft : planning::Foot::kRight;
            in.step.time_to_touchdown_s = plan_.time_to_touchdown_s;
            in.step.plan_age_s = (now - plan_.utime) * 1e-6;
            in.step.landing_m = {plan_.landing_pos_m[0], plan_.landing_pos_m[1]};
            in.nominal_landing_m = {plan_.nominal_landing_pos_m[0], plan_.nominal_landing_pos_m[1]};
            const auto& so = step_follower_.update(step_dt, in, cpg_.output().phase_rad,
                                                   cpg_.output().state == gait::CpgState::Walking);
            fb.frequency_delta_steps_s = step_follower_.phaseRateDelta(fb.frequency_delta_steps_s);
            fb.step_gcv_offset.x = so.step_offset.x();
            fb.step_gcv_offset.y = so.step_offset.y();
        }
        const auto& out = cpg_.update(want, target, step_dt, fb);
        // Power-on pose (robot.yaml) -> the gait's halt pose over startup_blend_s.
        const double sb = s_.startup_blend_s > 0.0 ? since / s_.startup_blend_s : 1.0;
        const Eigen::VectorXd q = sb >= 1.0
                                      ? out.joint.toVector()
                                      : gait::blendJoint(start_pose_, out.joint, sb).toVector();
        const Eigen::VectorXd qd = (q - q_prev_) / step_dt;
        const double a =
            s_.acceleration_filter_s > 0.0 ? step_dt / (s_.acceleration_filter_s + step_dt) : 1.0;
        qdd_ += a * ((qd - qd_prev_) / step_dt - qdd_);
        q_prev_ = q;
        qd_prev_ = qd;
        sc_ << out.support_coeff_left, out.support_coeff_right;
        if (s_.feedforward_torques)
            ff_.compute(q, qd, qdd_, sc_, tau_);
        else
            tau_.setZero();
        for (int i = 0; i < nj_; ++i) {
            cmd_.position_rad[i] = q[i];
            cmd_.velocity_rad_s[i] = qd[i];
            cmd_.acceleration_rad_s2[i] = qdd_[i];
            cmd_.feedforward_torque_nm[i] = tau_[i];
            cmd_.compliance[i] =
                sb >= 1.0 ? comp_[i]
                          : robot_.halt_compliance[i] +
                                gait::smoothstep(sb) * (comp_[i] - robot_.halt_compliance[i]);
        }
        cmd_.support_coeff_left = out.support_coeff_left;
        cmd_.support_coeff_right = out.support_coeff_right;
        cmd_.utime = now;
        cmd_.source_utime = have_est_ ? est_.source_utime : 0;
        node_.publish("JOINT_CMD", cmd_);

        gs_.utime = now;
        gs_.walking = out.walking;
        gs_.phase_rad = out.phase_rad;
        gs_.gait_frequency_hz = out.frequency_steps_s;
        gs_.support_foot = static_cast<int8_t>(out.support_foot);
        gs_.support_coeff_left = out.support_coeff_left;
        gs_.support_coeff_right = out.support_coeff_right;
        gs_.gait_cmd[0] = out.gcv.x;
        gs_.gait_cmd[1] = out.gcv.y;
        gs_.gait_cmd[2] = out.gcv.z;
        if (s_.feedback_enabled) {
            const auto& o = feedback_.output();
            gs_.fused_dev_rad[0] = o.deviation.roll_rad;
            gs_.fused_dev_rad[1] = o.deviation.pitch_rad;
            gs_.p_feed[0] = o.e.p.lat;
            gs_.p_feed[1] = o.e.p.sag;
            gs_.d_feed[0] = o.e.d.lat;
            gs_.d_feed[1] = o.e.d.sag;
            gs_.i_feed[0] = o.e.i.lat;
            gs_.i_feed[1] = o.e.i.sag;
            gs_.num_actions = static_cast<int32_t>(gait::kCorrectiveActions);
            gs_.action_name = action_names_;
            gs_.action_value.assign(o.actions.u.begin(), o.actions.u.end());
            gs_.timing_freq_delta_hz = o.timing.frequency_delta_steps_s;
            gs_.virtual_slope_height_m = o.virtual_slope.height_gradient_m;
        } else {
            gs_.num_actions = 0;
        }
        const auto& so = step_follower_.output();
        gs_.following_step_plan = s_.step_plan_enabled && so.following;
        gs_.step_plan_status = static_cast<int8_t>(so.status);
        gs_.step_freq_delta_hz = s_.step_plan_enabled ? so.frequency_delta_steps_s : 0.0;
        gs_.step_gcv_offset[0] = s_.step_plan_enabled ? so.step_offset.x() : 0.0;
        gs_.step_gcv_offset[1] = s_.step_plan_enabled ? so.step_offset.y() : 0.0;
        node_.publish("GAIT_STATE", gs_);
    }

  private:
    node::Node& node_;
    const node::RobotInfo robot_;
    const CpgControlSettings s_;
    const std::shared_ptr<const KidModels> models_;  // ff_ and cpg_ refer to it
    const model::FeedForwardTorques ff_;
    gait::Cpg cpg_;
    const double dt_;  // the loop period
    gait::FusedAngleFeedback feedback_;
    planning::StepPlanFollower step_follower_;
    const int nj_;
    est_state_t est_{};
    bool have_est_ = false;
    walk_cmd_t walk_{};
    int64_t walk_rx_us_ = -1;
    step_plan_t plan_{};
    bool have_plan_ = false;
    joint_cmd_t cmd_{};
    gait_state_t gs_{};
    gait::JointPose start_pose_;
    std::array<double, 18> comp_{};
    Eigen::VectorXd q_prev_, qd_prev_, qdd_, tau_, sc_;
    int64_t t_start_ = -1, t_prev_ = -1;
    std::vector<std::string> action_names_;
};

}  // namespace

node::ProcessSpec walkingControlSpec(const node::ProcessArgs& args) {
    const std::string name = "walking_control";
    auto cfg = node::loadProcessSection(args, name);
    auto opts = node::nodeOptions(name, args, cfg);
    auto robot = node::loadRobotInfo(args.robot_dir);
    const std::string controller = cfg.get<std::string>("controller", "cpg");
    if (controller != "cpg" && controller != "halt" && controller != "pd_gravity")
        throw common::ConfigError("walking_control.controller: unknown controller '" + controller +
                                  "' (cpg, halt, pd_gravity)");
    CpgControlSettings s;
    s.walk_enabled = controller == "cpg";
    s.use_feedforward = cfg.get<bool>("use_feedforward", true);
    s.feedforward_torques = cfg.get<bool>("feedforward_torques", true);
    s.startup_blend_s = cfg.getInRange("startup_blend_s", 1.0, 0.0, 10.0);
    s.command_timeout_s = cfg.getInRange("command_timeout_s", 0.5, 0.01, 60.0);
    s.acceleration_filter_s = cfg.getInRange("acceleration_filter_s", 0.02, 0.0, 1.0);
    s.cpg = cpgParams(cfg.optionalSection("cpg"));
    s.map = mapParams(cfg.optionalSection("command_map"));
    auto fbc = cfg.optionalSection("feedback");
    s.feedback_enabled = fbc.get<bool>("enabled", false);
    s.feedback = feedbackParams(fbc);
    const auto spc = cfg.optionalSection("step_plan");
    s.step_plan_enabled = spc.get<bool>("enabled", false);
    s.step_plan_turning = spc.get<bool>("turning", true);
    s.step_plan = stepPlanParams(spc, s.cpg, s.map);
    const auto pd_gravity = pdGravitySettings(cfg.optionalSection("pd_gravity"));
    cfg.finish();
    node::saveResolvedConfig(args, name, cfg);

    // The controller, one Process class each.
    if (controller == "pd_gravity") return {opts, pdGravityFactory(robot, pd_gravity)};
    auto models = loadKidModels(robot);
    return {opts, [robot, s, models, controller](node::Node& n) -> std::unique_ptr<node::Process> {
                return std::make_unique<CpgControl>(n, robot, s, models, controller);
            }};
}

}  // namespace stride::walking_control
