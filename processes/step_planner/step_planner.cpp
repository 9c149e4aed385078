// step_planner: a thin adapter over stride::planning::GaitStepPlanner (gait_step_planner.hpp: the
// step-timing paper's DCM planner beside the gait, its support switching, limit cycle, walking
// direction, steering and swing samples). Each tick (200 Hz) it reads the newest EST_STATE (DCM
// relative to the support foot, trunk yaw, stance foot orientation), WALK_CMD (velocity, walk
// flag), GAIT_STATE (gait phase) and NAV_GOAL (steering target) and publishes STEP_PLAN:
//   - valid while WALK_CMD.walk is set (and fresh) and EST_STATE is fresh; otherwise valid=false
//     (the other fields keep the last plan's) and the gait keeps its own timing;
//   - `support_switching: gait` switches when the gait's phase enters the other foot's support,
//     `timer` (and a GAIT_STATE that is stale or not walking) at the planned touchdown;
//   - WALK_CMD.wz_rad_s turns each step's frame by wz T_nom (STEP_PLAN.landing_yaw_rad, the swing
//     foot's yaw; walking_control turns by it); with `steering` the NAV_GOAL target's saturated
//     direction error replaces it (NAV_GOAL mode none ends steering; nav_goal_t.speed_m_s unused);
//   - STEP_PLAN.measured_dcm_m is the raw measurement, planned_dcm_m the one planned on (minus
//     the learned limit cycle); swing samples in the stance frame, z above the stance sole.

#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/nav_goal_t.hpp>
#include <stride/step_plan_t.hpp>
#include <stride/walk_cmd_t.hpp>

#include <cmath>
#include <string>

#include "step_planner.hpp"
#include "step_planner_config.hpp"
#include "stride/math/fused_angles.hpp"
#include "stride/node/message_checks.hpp"
#include "stride/node/options.hpp"
#include "stride/node/wire_vectors.hpp"
#include "stride/planning/gait_step_planner.hpp"

namespace stride::processes {

namespace {

// EST_STATE beyond the shared check: the DCM of a robot that can still be planned for lies within
// a few step lengths.
std::string checkEst(const est_state_t& m) {
    const std::string why = node::checkEstState(m);
    if (!why.empty()) return why;
    if (!node::allFinite(m.stance_foot_quat_wxyz, 4)) return "nan";
    if (std::abs(m.dcm_m[0]) > 2.0 || std::abs(m.dcm_m[1]) > 2.0) return "range";
    return "";
}

// Yaw of EST_STATE's stance foot (odom <- foot; zero before the estimator's stance frame runs).
double footYaw(const double q[4]) {
    const Eigen::Quaterniond f(q[0], q[1], q[2], q[3]);
    return f.norm() > 1e-9 ? math::fusedFromQuat(f.normalized()).fused_yaw : 0.0;
}

planning::SteeringTarget steeringTarget(const nav_goal_t& m) {
    planning::SteeringTarget t;
    t.mode = static_cast<planning::SteeringMode>(m.mode);
    t.direction_rad = m.heading_rad;
    t.door_y_m = m.door_y_m;
    t.door_gain = m.door_gain;
    t.destination_m = {m.target_x_m, m.target_y_m};
    return t;
}

// NAV_GOAL beyond the shared check: a target the steering law accepts.
std::string checkNav(const nav_goal_t& m) {
    const std::string why = node::checkNavGoal(m);
    if (!why.empty()) return why;
    try {
        planning::validate(steeringTarget(m));
    } catch (const std::invalid_argument&) {
        return "range";
    }
    return "";
}

class StepPlanner : public node::Process {
  public:
    StepPlanner(node::Node& n, const StepPlannerSettings& params)
        : node_(n), params_(params), planner_(params.planner) {
        n.subscribe<est_state_t>(
            "EST_STATE",
            [this](const est_state_t& m) {
                est_ = m;
                est_rx_ = node_.nowUs();
            },
            checkEst);
        n.subscribe<gait_state_t>(
            "GAIT_STATE",
            [this](const gait_state_t& m) {
                gait_ = m;
                gait_rx_ = node_.nowUs();
            },
            node::checkGaitState);
        n.subscribe<walk_cmd_t>(
            "WALK_CMD",
            [this](const walk_cmd_t& m) {
                walk_ = m;
                walk_rx_ = node_.nowUs();
            },
            node::checkWalkCmd);
        n.subscribe<nav_goal_t>(
            "NAV_GOAL", [this](const nav_goal_t& m) { in_.target = steeringTarget(m); }, checkNav);
        plan_.num_swing_samples = 0;
        // Capacity once, so the per-cycle resizes do not allocate.
        plan_.swing_time_s.reserve(static_cast<std::size_t>(params_.planner.swing_samples));
        plan_.swing_pos_m.reserve(static_cast<std::size_t>(params_.planner.swing_samples));
    }

    void tick(int64_t now) override {
        if (t0_us_ < 0) t0_us_ = now;
        const auto fresh = [now](int64_t rx, double timeout_s) {
            return rx >= 0 && static_cast<double>(now - rx) * 1e-6 <= timeout_s;
        };
        in_.time_s = static_cast<double>(now - t0_us_) * 1e-6;
        in_.walking = walk_.walk && fresh(walk_rx_, params_.command_timeout_s);
        in_.have_estimate = fresh(est_rx_, params_.input_timeout_s);
        in_.new_estimate = est_.utime != odometry_utime_;
        if (in_.have_estimate) odometry_utime_ = est_.utime;
        // support_foot is SIDE_LEFT or SIDE_RIGHT: checkEstState rejected any other value.
        in_.estimate_support = common::fromWire(est_.support_foot).side;
        in_.dcm_m = {est_.dcm_m[0], est_.dcm_m[1]};
        in_.com_m = {est_.com_pos_m[0], est_.com_pos_m[1]};
        in_.yaw_rad = est_.fused_yaw_rad;
        in_.support_foot_yaw_rad = footYaw(est_.stance_foot_quat_wxyz);
        // The phase only tells touchdowns while the gait walks (standing, it rests at 0).
        in_.gait_walking = fresh(gait_rx_, params_.input_timeout_s) && gait_.walking;
        in_.gait_phase_rad = gait_.phase_rad;
        in_.velocity_m_s = {walk_.vx_m_s, walk_.vy_m_s};
        in_.yaw_rate_rad_s = walk_.wz_rad_s;
        const auto& out = planner_.step(in_);
        if (out.steered_step) node_.counters().increment("steering/steps");
        if (out.status == planning::GaitStepPlannerStatus::kNoEstimate)
            node_.counters().increment("EST_STATE/stale");
        node_.setState(out.status == planning::GaitStepPlannerStatus::kSteering
                           ? std::string("steering: ") + planning::toString(in_.target.mode)
                           : planning::toString(out.status));
        encode(now, out);
        node_.publish("STEP_PLAN", plan_);
    }

  private:
    void encode(int64_t now, const planning::GaitStepPlannerOutput& out) {
        plan_.utime = now;
        plan_.valid = out.valid;
        node::put2(out.measured_dcm_m, plan_.measured_dcm_m);
        node::put2(out.planned_dcm_m, plan_.planned_dcm_m);
        const auto ns = out.swing_time_s.size();
        plan_.num_swing_samples = static_cast<int32_t>(ns);
        plan_.swing_time_s = out.swing_time_s;
        plan_.swing_pos_m.resize(ns, std::vector<double>(3, 0.0));
        for (std::size_t k = 0; k < ns; ++k)
            plan_.swing_pos_m[k] = {out.swing_pos_m[k].x(), out.swing_pos_m[k].y(),
                                    out.swing_pos_m[k].z()};
        if (!out.valid) {
            plan_.support_foot = est_.support_foot;
            return;  // the other fields keep the last plan's values
        }
        const planning::StepPlan& p = out.plan;
        const auto& a = p.adaptation;
        plan_.support_foot = common::toWire(p.stance_foot);
        plan_.step_index = p.step_index;
        plan_.qp_status = static_cast<int8_t>(a.status);
        plan_.time_in_step_s = p.time_in_step_s;
        plan_.step_duration_s = a.step_duration_s;
        plan_.time_to_touchdown_s = a.time_to_touchdown_s;
        node::put2(a.landing_local_m, plan_.landing_pos_m);
        plan_.landing_yaw_rad = p.nominal.yaw_change_rad;
        node::put2(a.dcm_offset_m, plan_.dcm_offset_m);
        plan_.nominal_step_duration_s = p.nominal.duration_s;
        node::put2(p.nominal.landing_m, plan_.nominal_landing_pos_m);
        node::put2(p.nominal.dcm_offset_m, plan_.nominal_dcm_offset_m);
    }

    node::Node& node_;
    const StepPlannerSettings params_;
    planning::GaitStepPlanner planner_;
    planning::GaitStepPlannerInput in_;
    est_state_t est_{};
    gait_state_t gait_{};
    walk_cmd_t walk_{};
    int64_t est_rx_ = -1, gait_rx_ = -1, walk_rx_ = -1;  // loop time of the last accepted message
    int64_t odometry_utime_ = -1;  // EST_STATE sample the planner's odometry last took
    step_plan_t plan_{};
    int64_t t0_us_ = -1;
};

}  // namespace

node::ProcessSpec stepPlannerSpec(const node::ProcessArgs& args) {
    const std::string name = "step_planner";
    auto cfg = node::loadProcessSection(args, name);
    auto opts = node::nodeOptions(name, args, cfg);
    const StepPlannerSettings params = stepPlannerSettings(cfg);
    cfg.finish();
    node::saveResolvedConfig(args, name, cfg);
    return {opts, [params](node::Node& n) -> std::unique_ptr<node::Process> {
                return std::make_unique<StepPlanner>(n, params);
            }};
}

}  // namespace stride::processes
