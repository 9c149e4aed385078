// walking_control, controllers cpg and halt: the gait. Reads EST_STATE, WALK_CMD, STEP_PLAN; writes
// JOINT_CMD and GAIT_STATE. A thin adapter around stride::walking::KidWalking (libs/walking: the
// walk command -> the CPG of the fused-angle paper §III-C with the fused angle feedback of §V and
// the step plan follower when enabled -> the joint command with its feed-forward torques): the
// messages decoded into its Input, one step() per tick, its Output encoded.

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
#include "stride/model/kid_robot.hpp"
#include "stride/node/message_checks.hpp"
#include "stride/node/options.hpp"
#include "stride/node/robot_info.hpp"
#include "stride/walking/kid_walking.hpp"

namespace stride::walking_control {

namespace {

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

// Controllers `cpg` and `halt`: WALK_CMD, EST_STATE, STEP_PLAN -> KidWalking -> JOINT_CMD,
// GAIT_STATE.
class CpgControl : public node::Process {
  public:
    CpgControl(node::Node& n, node::RobotInfo robot, const walking::KidWalkingParams& params,
               std::shared_ptr<const walking::KidModels> models, std::string controller)
        : node_(n),
          robot_(std::move(robot)),
          walking_(params, std::move(models), static_cast<double>(n.periodUs()) * 1e-6,
                   startPose(robot_), startCompliance(robot_)) {
        n.subscribe<est_state_t>(
            "EST_STATE",
            [this](const est_state_t& m) {
                in_.estimate = {true, m.utime, m.fused_roll_rad, m.fused_pitch_rad};
                est_source_utime_ = m.source_utime;
            },
            node::checkEstState);
        n.subscribe<walk_cmd_t>(
            "WALK_CMD",
            [this](const walk_cmd_t& m) {
                in_.walk = {true, node_.nowUs(), m.walk != 0, m.vx_m_s, m.vy_m_s, m.wz_rad_s};
            },
            node::checkWalkCmd);
        n.subscribe<step_plan_t>(
            "STEP_PLAN", [this](const step_plan_t& m) { onStepPlan(m); }, node::checkStepPlan);
        const int nj = static_cast<int>(robot_.joint_names.size());
        cmd_.num_joints = nj;
        cmd_.name = robot_.joint_names;
        cmd_.position_rad = robot_.halt_positions_rad;
        cmd_.velocity_rad_s.assign(nj, 0.0);
        cmd_.acceleration_rad_s2.assign(nj, 0.0);
        cmd_.feedforward_torque_nm.assign(nj, 0.0);
        cmd_.compliance = robot_.halt_compliance;
        cmd_.use_feedforward = params.use_feedforward;
        cmd_.mode = joint_cmd_t::MODE_POSITION;
        cmd_.stiffness_nm_rad.assign(nj, 0.0);
        cmd_.damping_nm_s_rad.assign(nj, 0.0);
        for (std::size_t k = 0; k < gait::kCorrectiveActions; ++k)
            action_names_.emplace_back(gait::name(static_cast<gait::CorrectiveAction>(k)));
        gs_.controller = std::move(controller);
    }

    void tick(int64_t now) override {
        in_.now_us = now;
        const auto& out = walking_.step(in_);
        for (std::size_t i = 0; i < cmd_.position_rad.size(); ++i) {
            const auto j = static_cast<Eigen::Index>(i);
            cmd_.position_rad[i] = out.joint.position_rad[j];
            cmd_.velocity_rad_s[i] = out.joint.velocity_rad_s[j];
            cmd_.acceleration_rad_s2[i] = out.joint.acceleration_rad_s2[j];
            cmd_.feedforward_torque_nm[i] = out.feedforward_torque_nm[j];
            cmd_.compliance[i] = out.joint.compliance[i];
        }
        cmd_.support_coeff_left = out.gait.support_coeff_left;
        cmd_.support_coeff_right = out.gait.support_coeff_right;
        cmd_.utime = now;
        cmd_.source_utime = in_.estimate.received ? est_source_utime_ : 0;
        node_.publish("JOINT_CMD", cmd_);
        publishGaitState(now, out);
    }

  private:
    void onStepPlan(const step_plan_t& m) {
        auto& p = in_.plan;
        p.received = true;
        p.valid = m.valid != 0;
        p.utime_us = m.utime;
        p.support = common::fromWire(m.support_foot).side;  // checked: checkStepPlan
        p.time_to_touchdown_s = m.time_to_touchdown_s;
        p.landing_m = {m.landing_pos_m[0], m.landing_pos_m[1]};
        p.nominal_landing_m = {m.nominal_landing_pos_m[0], m.nominal_landing_pos_m[1]};
        p.landing_yaw_rad = m.landing_yaw_rad;
        p.nominal_step_duration_s = m.nominal_step_duration_s;
    }

    void publishGaitState(int64_t now, const walking::KidWalkingOutput& out) {
        const auto& g = out.gait;
        gs_.utime = now;
        gs_.walking = g.walking;
        gs_.phase_rad = g.phase_rad;
        gs_.gait_frequency_hz = g.frequency_steps_s;
        gs_.support_foot = common::toWire(g.support_foot);
        gs_.support_coeff_left = g.support_coeff_left;
        gs_.support_coeff_right = g.support_coeff_right;
        gs_.gait_cmd[0] = g.gcv.x;
        gs_.gait_cmd[1] = g.gcv.y;
        gs_.gait_cmd[2] = g.gcv.z;
        if (walking_.params().feedback_enabled) {
            const auto& o = out.feedback;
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
        const auto& so = out.step_plan;  // the follower's defaults when it is off
        gs_.following_step_plan = so.following;
        gs_.step_plan_status = static_cast<int8_t>(so.status);
        gs_.step_freq_delta_hz = so.frequency_delta_steps_s;
        gs_.step_gcv_offset[0] = so.step_offset.x();
        gs_.step_gcv_offset[1] = so.step_offset.y();
        node_.publish("GAIT_STATE", gs_);
    }

    node::Node& node_;
    const node::RobotInfo robot_;
    walking::KidWalking walking_;
    walking::KidWalkingInput in_;  // the newest messages
    int64_t est_source_utime_ = 0;
    joint_cmd_t cmd_{};
    gait_state_t gs_{};
    std::vector<std::string> action_names_;
};

}  // namespace

ProcessFactory cpgControlFactory(const node::RobotInfo& robot,
                                 const walking::KidWalkingParams& settings,
                                 const std::string& controller) {
    // Canonical order = kidJointOrder(); robot.yaml must agree.
    if (robot.joint_names != model::kidJointOrder())
        throw common::ConfigError(
            "walking_control: expected the kid robot's 18 joints in its "
            "order, robot.yaml has " +
            std::to_string(robot.joint_names.size()));
    auto models = std::make_shared<const walking::KidModels>(walking::KidModels::fromModel(
        model::RobotModel::fromUrdfFile(robot.urdf_path, model::kidJointOrder())));
    return [robot, settings, models, controller](node::Node& n) -> std::unique_ptr<node::Process> {
        return std::make_unique<CpgControl>(n, robot, settings, models, controller);
    };
}

}  // namespace stride::walking_control
