// walking_control, controllers cpg and halt: the gait. Reads EST_STATE, WALK_CMD, STEP_PLAN; writes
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

#include "cpg_control.hpp"
#include "stride/gait/cpg.hpp"
#include "stride/gait/feedback_pipeline.hpp"
#include "stride/gait/joint_command.hpp"
#include "stride/model/feed_forward_torques.hpp"
#include "stride/model/kid_robot.hpp"
#include "stride/node/message_checks.hpp"
#include "stride/node/options.hpp"
#include "stride/node/robot_info.hpp"
#include "stride/planning/step_plan_follower.hpp"

namespace stride::walking_control {

namespace {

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

// The robot.yaml halt pose and compliances: where the start-up blend starts.
Eigen::VectorXd startPose(const node::RobotInfo& robot) {
    return Eigen::Map<const Eigen::VectorXd>(
        robot.halt_positions_rad.data(),
        static_cast<Eigen::Index>(robot.halt_positions_rad.size()));
}

std::array<double, 18> startCompliance(const node::RobotInfo& robot) {
    std::array<double, 18> c{};
    std::copy_n(robot.halt_compliance.begin(), c.size(), c.begin());
    return c;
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
          joint_command_(s_.joint_command, startPose(robot_), startCompliance(robot_)),
          nj_(static_cast<int>(robot_.joint_names.size())) {
        n.subscribe<est_state_t>(
            "EST_STATE",
            [this](const est_state_t& m) {
                est_ = m;
                have_est_ = true;
            },
            node::checkEstState);
        n.subscribe<walk_cmd_t>(
            "WALK_CMD",
            [this](const walk_cmd_t& m) {
                walk_ = m;
                walk_rx_us_ = node_.nowUs();
            },
            node::checkWalkCmd);
        n.subscribe<step_plan_t>(
            "STEP_PLAN",
            [this](const step_plan_t& m) {
                plan_ = m;
                have_plan_ = true;
            },
            node::checkStepPlan);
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
        const bool want =
            s_.walk_enabled && fresh && walk_.walk && since >= s_.joint_command.startup_blend_s;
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
            in.step.stance = common::fromWire(plan_.support_foot).side;  // checked: checkStepPlan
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
        // Power-on pose (robot.yaml) -> the gait's pose, differentiated (JointCommandFilter).
        joint_in_.since_start_s = since;
        joint_in_.dt_s = step_dt;
        joint_in_.pose = out.joint;
        joint_in_.compliance = s_.cpg.compliance.toArray();
        const auto& jc = joint_command_.step(joint_in_);
        sc_ << out.support_coeff_left, out.support_coeff_right;
        if (s_.feedforward_torques)
            ff_.compute(jc.position_rad, jc.velocity_rad_s, jc.acceleration_rad_s2, sc_, tau_);
        else
            tau_.setZero();
        for (int i = 0; i < nj_; ++i) {
            cmd_.position_rad[i] = jc.position_rad[i];
            cmd_.velocity_rad_s[i] = jc.velocity_rad_s[i];
            cmd_.acceleration_rad_s2[i] = jc.acceleration_rad_s2[i];
            cmd_.feedforward_torque_nm[i] = tau_[i];
            cmd_.compliance[i] = jc.compliance[static_cast<std::size_t>(i)];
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
        gs_.support_foot = common::toWire(out.support_foot);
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
    gait::JointCommandFilter joint_command_;
    const int nj_;
    est_state_t est_{};
    bool have_est_ = false;
    walk_cmd_t walk_{};
    int64_t walk_rx_us_ = -1;
    step_plan_t plan_{};
    bool have_plan_ = false;
    joint_cmd_t cmd_{};
    gait_state_t gs_{};
    gait::JointCommandInput joint_in_;
    Eigen::VectorXd tau_, sc_;
    int64_t t_start_ = -1, t_prev_ = -1;
    std::vector<std::string> action_names_;
};

}  // namespace

ProcessFactory cpgControlFactory(const node::RobotInfo& robot, const CpgControlSettings& settings,
                                 const std::string& controller) {
    auto models = loadKidModels(robot);
    return [robot, settings, models, controller](node::Node& n) -> std::unique_ptr<node::Process> {
        return std::make_unique<CpgControl>(n, robot, settings, models, controller);
    };
}

}  // namespace stride::walking_control
