// step_planner: a thin adapter over stride::planning::DcmStepPlanner (step-timing paper, stage 1
// at every step start, stage 2 QP and swing trajectory every cycle).
//
// Each tick (200 Hz) it reads the newest EST_STATE (DCM relative to the support foot), WALK_CMD
// (velocity, walk flag) and GAIT_STATE (gait phase) and publishes STEP_PLAN:
//   - valid while WALK_CMD.walk is set (and fresh) and EST_STATE is fresh; otherwise valid=false
//     and the gait keeps its own timing. Walking starts with reset() on the phase's support foot.
//   - support switching: `support_switching: gait` switches when the gait's phase enters the other
//     foot's support (touchdown at mu = 0 right, mu = π left, libs/gait feedback_types.hpp);
//     without a fresh GAIT_STATE reporting walking, and with `timer`, at the planned touchdown
//     (the LIPM's rule).
//   - the planner's world frame starts at the first stance foot; each new stance foot is placed at
//     the planned landing point. Turning: WALK_CMD.wz_rad_s turns each step's frame by wz T_nom
//     (STEP_PLAN.landing_yaw_rad, the swing foot's yaw; walking_control turns by it). With
//     `heading_from_estimator` each new step's frame takes the trunk yaw at its touchdown
//     (EST_STATE.fused_yaw_rad) and the DCM is turned into the world by the current yaw, so the
//     plan follows the robot's real heading, not the one it planned.
//   - `steering` (steering paper §7, stride::planning::steer): NAV_GOAL (direction, door,
//     destination) sets a target; at each touchdown the target direction C_k is computed from the
//     feet's midpoint (stride::planning::SupportOdometry over EST_STATE) and the trunk yaw as q0,
//     and the error saturated at Q_sat is that step's yaw change, replacing WALK_CMD.wz_rad_s.
//     NAV_GOAL mode none ends steering. Speed stays WALK_CMD's (nav_goal_t.speed_m_s unused).
//   - the measured DCM is relative to EST_STATE's support foot: the planner's stance foot, or,
//     when the estimator already switched (or has not yet), the swing foot's desired position.
//   - swing samples: `swing_samples` points from now to touchdown, swing_time_s measured from now,
//     positions in the stance frame (the same frame as landing_pos_m), z above the stance sole.
//   - `limit_cycle`: the planner plans on the measured DCM minus the gait's learned deviation from
//     the LIPM's nominal DCM at this phase of the step (stride::planning::DcmLimitCycle), so the
//     undisturbed plan is nominal and only disturbances are answered; STEP_PLAN.measured_dcm_m
//     stays the raw measurement.

#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/nav_goal_t.hpp>
#include <stride/step_plan_t.hpp>
#include <stride/walk_cmd_t.hpp>

#include <cmath>
#include <string>

#include "step_planner.hpp"
#include "stride/math/rotations.hpp"
#include "stride/node/options.hpp"
#include "stride/planning/dcm_limit_cycle.hpp"
#include "stride/planning/gait_coupling.hpp"
#include "stride/planning/steering.hpp"
#include "stride/planning/step_planner.hpp"
#include "stride/planning/support_odometry.hpp"

namespace stride::processes {

namespace {

using planning::Foot;

constexpr double kPi = 3.14159265358979323846;

struct ProcessParams {
    planning::StepPlannerParams planner;
    bool switch_on_gait_phase = true;
    double command_timeout_s = 0.5;
    double input_timeout_s = 0.1;
    int swing_samples = 10;
    planning::DcmLimitCycleParams limit_cycle;
    bool heading_from_estimator = false;
    bool steering_enabled = false;
    planning::SteeringParams steering;
};

// Reads the `step_planner` section. Bounds of the kid robot (0.9 m, CoM ~0.45 m): the step-timing
// paper's Table I scaled by leg length (L, W) and by sqrt(z0) (T); see config/processes.yaml.
ProcessParams loadParams(const common::Config& c) {
    ProcessParams p;
    p.command_timeout_s = c.getInRange("command_timeout_s", p.command_timeout_s, 0.01, 10.0);
    p.input_timeout_s = c.getInRange("input_timeout_s", p.input_timeout_s, 0.005, 10.0);
    p.swing_samples = static_cast<int>(c.getInRange("swing_samples", p.swing_samples, 0, 100));
    const auto sw = c.get<std::string>("support_switching", "gait");
    if (sw != "gait" && sw != "timer")
        c.fail("support_switching", "must be gait or timer, got '" + sw + "'");
    p.switch_on_gait_phase = sw == "gait";
    const auto lc = c.optionalSection("limit_cycle");
    auto& l = p.limit_cycle;
    l.enabled = lc.get<bool>("enabled", l.enabled);
    l.bins = static_cast<int>(lc.getInRange("bins", l.bins, 1, 1000));
    l.learning_rate = lc.getInRange("learning_rate", l.learning_rate, 1e-4, 1.0);
    l.warmup_visits = static_cast<int>(lc.getInRange("warmup_visits", l.warmup_visits, 0, 1e6));
    l.max_deviation_m = lc.getInRange("max_deviation_m", l.max_deviation_m, 1e-3, 2.0);

    p.heading_from_estimator = c.get<bool>("heading_from_estimator", p.heading_from_estimator);
    const auto st = c.optionalSection("steering");
    p.steering_enabled = st.get<bool>("enabled", p.steering_enabled);
    p.steering.saturation_rad =
        st.getInRange("saturation_deg", p.steering.saturation_rad * 180.0 / kPi, 0.1, 90.0) * kPi /
        180.0;
    p.steering.turn_gain = st.getInRange("turn_gain", p.steering.turn_gain, 0.01, 1.0);
    p.steering.arrival_radius_m =
        st.getInRange("arrival_radius_m", p.steering.arrival_radius_m, 0.0, 10.0);
    if (p.steering_enabled && !p.heading_from_estimator)
        st.fail("enabled", "steering needs heading_from_estimator: true (q0 is the measured yaw)");

    auto& pl = p.planner;
    pl.lipm.com_height_m = 0.45;
    const auto lipm = c.optionalSection("lipm");
    pl.lipm.com_height_m = lipm.getInRange("com_height_m", pl.lipm.com_height_m, 0.1, 2.0);
    pl.lipm.gravity_m_s2 = lipm.getInRange("gravity_m_s2", pl.lipm.gravity_m_s2, 1.0, 20.0);

    auto& nom = pl.nominal;
    auto& lim = nom.limits;
    lim = {-0.15, 0.15, 0.11, 0.26, 0.3, 0.7};
    nom.pelvis_width_m = 0.15;
    const auto n = c.optionalSection("nominal");
    nom.pelvis_width_m = n.getInRange("pelvis_width_m", nom.pelvis_width_m, 0.0, 1.0);
    lim.step_length_min_m = n.getInRange("step_length_min_m", lim.step_length_min_m, -2.0, 0.0);
    lim.step_length_max_m = n.getInRange("step_length_max_m", lim.step_length_max_m, 0.0, 2.0);
    lim.step_width_min_m = n.getInRange("step_width_min_m", lim.step_width_min_m, 0.0, 2.0);
    lim.step_width_max_m = n.getInRange("step_width_max_m", lim.step_width_max_m, 0.0, 2.0);
    lim.step_duration_min_s =
        n.getInRange("step_duration_min_s", lim.step_duration_min_s, 0.01, 5.0);
    lim.step_duration_max_s =
        n.getInRange("step_duration_max_s", lim.step_duration_max_s, 0.01, 5.0);
    if (lim.step_length_min_m >= lim.step_length_max_m)
        n.fail("step_length_max_m", "must exceed step_length_min_m");
    if (lim.step_width_min_m >= lim.step_width_max_m)
        n.fail("step_width_max_m", "must exceed step_width_min_m");
    if (lim.step_duration_min_s >= lim.step_duration_max_s)
        n.fail("step_duration_max_s", "must exceed step_duration_min_s");
    if (nom.pelvis_width_m < lim.step_width_min_m || nom.pelvis_width_m > lim.step_width_max_m)
        n.fail("pelvis_width_m", "must lie in [step_width_min_m, step_width_max_m]");
    const auto ltb = n.get<std::string>("lateral_timing_bound", "foot_separation");
    if (ltb == "foot_separation")
        nom.lateral_timing_bound = planning::LateralTimingBound::kFootSeparation;
    else if (ltb == "paper_eq7")
        nom.lateral_timing_bound = planning::LateralTimingBound::kPaperEq7;
    else
        n.fail("lateral_timing_bound", "must be foot_separation or paper_eq7, got '" + ltb + "'");

    auto& ad = pl.adaptation;
    const auto a = c.optionalSection("adaptation");
    ad.timing_adaptation_enabled =
        a.get<bool>("timing_adaptation_enabled", ad.timing_adaptation_enabled);
    ad.location_adaptation_enabled =
        a.get<bool>("location_adaptation_enabled", ad.location_adaptation_enabled);
    ad.weight_step_x = a.getInRange("weight_step_x", ad.weight_step_x, 1e-6, 1e9);
    ad.weight_step_y = a.getInRange("weight_step_y", ad.weight_step_y, 1e-6, 1e9);
    ad.weight_tau = a.getInRange("weight_tau", ad.weight_tau, 1e-6, 1e9);
    ad.weight_offset_x = a.getInRange("weight_offset_x", ad.weight_offset_x, 1e-6, 1e9);
    ad.weight_offset_y = a.getInRange("weight_offset_y", ad.weight_offset_y, 1e-6, 1e9);
    ad.min_time_to_touchdown_s =
        a.getInRange("min_time_to_touchdown_s", ad.min_time_to_touchdown_s, 0.0, 1.0);
    ad.offset_tolerance_m = a.getInRange("offset_tolerance_m", ad.offset_tolerance_m, 0.0, 1.0);

    auto& s = pl.swing;
    s.apex_height_m = 0.05;
    s.max_height_m = 0.08;
    const auto sc = c.optionalSection("swing");
    s.enabled = sc.get<bool>("enabled", s.enabled);
    s.apex_height_m = sc.getInRange("apex_height_m", s.apex_height_m, 0.0, 1.0);
    s.max_height_m = sc.getInRange("max_height_m", s.max_height_m, 0.0, 1.0);
    s.height_samples = static_cast<int>(sc.getInRange("height_samples", s.height_samples, 1, 64));
    s.weight_apex = sc.getInRange("weight_apex", s.weight_apex, 0.0, 1e9);
    s.weight_acceleration = sc.getInRange("weight_acceleration", s.weight_acceleration, 0.0, 1e9);
    if (s.apex_height_m > s.max_height_m) sc.fail("apex_height_m", "must not exceed max_height_m");
    return p;
}

std::string checkEst(const est_state_t& m) {
    if (!node::allFinite(m.dcm_m, 3) || !node::allFinite(m.com_pos_m, 3) ||
        !std::isfinite(m.omega0_rad_s))
        return "nan";
    if (m.support_foot != 0 && m.support_foot != 1) return "range";
    // The DCM of a robot that can still be planned for lies within a few step lengths.
    if (std::abs(m.dcm_m[0]) > 2.0 || std::abs(m.dcm_m[1]) > 2.0 || m.omega0_rad_s < 0.0 ||
        m.omega0_rad_s > 100.0)
        return "range";
    return "";
}

std::string checkGait(const gait_state_t& m) {
    if (!std::isfinite(m.phase_rad) || !std::isfinite(m.gait_frequency_hz)) return "nan";
    if (std::abs(m.phase_rad) > kPi + 1e-6 || (m.support_foot != 0 && m.support_foot != 1))
        return "range";
    return "";
}

std::string checkWalk(const walk_cmd_t& m) {
    if (!std::isfinite(m.vx_m_s) || !std::isfinite(m.vy_m_s) || !std::isfinite(m.wz_rad_s))
        return "nan";
    if (std::abs(m.vx_m_s) > 2.0 || std::abs(m.vy_m_s) > 2.0 || std::abs(m.wz_rad_s) > 10.0)
        return "range";
    return "";
}

Foot footOf(int8_t f) {
    return f == 0 ? Foot::kLeft : Foot::kRight;
}

std::string checkNav(const nav_goal_t& m) {
    if (!std::isfinite(m.heading_rad) || !std::isfinite(m.target_x_m) ||
        !std::isfinite(m.target_y_m) || !std::isfinite(m.door_y_m) || !std::isfinite(m.door_gain))
        return "nan";
    if (m.mode < nav_goal_t::MODE_NONE || m.mode > nav_goal_t::MODE_DESTINATION) return "range";
    planning::SteeringTarget t;
    t.mode = static_cast<planning::SteeringMode>(m.mode);
    t.door_y_m = m.door_y_m;
    t.door_gain = m.door_gain;
    t.destination_m = {m.target_x_m, m.target_y_m};
    try {
        planning::validate(t);
    } catch (const std::invalid_argument&) {
        return "range";
    }
    return "";
}

class StepPlanner : public node::Process {
  public:
    StepPlanner(node::Node& n, const ProcessParams& params)
        : node_(n), params_(params), planner_(params.planner), limit_cycle_(params.limit_cycle) {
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
            checkGait);
        n.subscribe<walk_cmd_t>(
            "WALK_CMD",
            [this](const walk_cmd_t& m) {
                walk_ = m;
                walk_rx_ = node_.nowUs();
            },
            checkWalk);
        n.subscribe<nav_goal_t>(
            "NAV_GOAL",
            [this](const nav_goal_t& m) {
                planning::SteeringTarget t;
                t.mode = static_cast<planning::SteeringMode>(m.mode);
                t.direction_rad = m.heading_rad;
                t.door_y_m = m.door_y_m;
                t.door_gain = m.door_gain;
                t.destination_m = {m.target_x_m, m.target_y_m};
                nav_ = t;
            },
            checkNav);
        plan_.num_swing_samples = 0;
        // Capacity once, so the per-cycle resizes do not allocate.
        plan_.swing_time_s.reserve(static_cast<std::size_t>(params_.swing_samples));
        plan_.swing_pos_m.reserve(static_cast<std::size_t>(params_.swing_samples));
    }

    void tick(int64_t now) override {
        auto& n = node_;
        const auto& params = params_;
        auto& planner = planner_;
        auto& plan = plan_;
        const auto& est = est_;
        const auto& walk = walk_;
        const auto& gait = gait_;
        const auto& nav = nav_;
        const double lp = params.planner.nominal.pelvis_width_m;
        auto fresh = [](int64_t rx, int64_t now_us, double timeout_s) {
            return rx >= 0 && static_cast<double>(now_us - rx) * 1e-6 <= timeout_s;
        };
        if (t0_us_ < 0) t0_us_ = now;
        const double t = static_cast<double>(now - t0_us_) * 1e-6;
        plan.utime = now;
        const bool walking = walk.walk && fresh(walk_rx_, now, params.command_timeout_s);
        const bool have_est = fresh(est_rx_, now, params.input_timeout_s);
        // The phase only tells touchdowns while the gait walks (standing, it rests at 0).
        const bool have_gait = fresh(gait_rx_, now, params.input_timeout_s) && gait.walking;
        if (have_est && est.utime != odometry_utime_) {
            odometry_utime_ = est.utime;
            odometry_.step({est.fused_yaw_rad, footOf(est.support_foot),
                            Eigen::Vector2d(est.com_pos_m[0], est.com_pos_m[1])});
        }
        if (!walking || !have_est) {
            if (walking) n.counters().increment("EST_STATE/stale");
            active_ = false;
            plan.valid = false;
            plan.num_swing_samples = 0;
            plan.swing_time_s.clear();
            plan.swing_pos_m.clear();
            plan.support_foot = est.support_foot;
            plan.measured_dcm_m[0] = plan.planned_dcm_m[0] = est.dcm_m[0];
            plan.measured_dcm_m[1] = plan.planned_dcm_m[1] = est.dcm_m[1];
            n.setState(walking ? "no EST_STATE: plan invalid" : "standing");
            n.publish("STEP_PLAN", plan);
            return;
        }
        const Eigen::Vector2d velocity(walk.vx_m_s, walk.vy_m_s);
        const Foot phase_support =
            have_gait ? planning::supportFootFromPhase(gait.phase_rad) : footOf(est.support_foot);
        const double heading_now = math::wrapAngle(est.fused_yaw_rad);
        const bool steer_on = params.steering_enabled && nav.mode != planning::SteeringMode::kNone;
        // The steering law once per step, at its start (the Poincaré section of §7): q0 is the
        // trunk yaw at the touchdown, the position the midpoint of the last two supports.
        auto steerStep = [&](double step_duration_s) {
            steering_ = steer_on
                            ? planning::steer(params.steering, nav,
                                              {odometry_.output().feet_midpoint_m, heading_now})
                            : planning::SteeringOutput{};
            steer_yaw_rate_rad_s_ = steer_on ? steering_.turn_rad / step_duration_s : 0.0;
            if (steer_on) n.counters().increment("steering/steps");
        };
        auto yawRate = [&] { return steer_on ? steer_yaw_rate_rad_s_ : walk.wz_rad_s; };
        auto beginNext = [&] {
            if (params.heading_from_estimator) planner.setHeading(heading_now);
            steerStep(planner.plan().nominal.duration_s);
            planner.setYawRate(yawRate());
            planner.switchSupport(t, planner.plan().landing_world_m);
        };
        if (!active_) {
            // Stance foot at the origin, the swing foot beside it at the pelvis width.
            const Eigen::Vector2d swing(0.0, phase_support == Foot::kLeft ? -lp : lp);
            steerStep(planning::computeNominalStep(params.planner.nominal, planner.omega(),
                                                   velocity, phase_support)
                          .duration_s);
            planner.reset(t, phase_support, Eigen::Vector2d::Zero(), swing,
                          params.heading_from_estimator ? heading_now : 0.0, velocity, yawRate());
            active_ = true;
        } else if (params.switch_on_gait_phase && have_gait) {
            if (phase_support != planner.plan().stance_foot) beginNext();
        } else if (planner.touchdownDue(t)) {
            beginNext();
        }
        n.setState(params.switch_on_gait_phase && !have_gait ? "walking (gait not walking: timer)"
                   : !steer_on                               ? "walking"
                   : steering_.reached
                       ? "walking, destination reached"
                       : std::string("walking, steering: ") + planning::toString(nav.mode));

        const planning::StepPlan& before = planner.plan();
        const Eigen::Vector2d ref = footOf(est.support_foot) == before.stance_foot
                                        ? before.stance.origin_m
                                        : Eigen::Vector2d(before.swing.position_m.head<2>());
        // EST_STATE's DCM is in the trunk's yaw frame: turned by the measured yaw, or (the
        // straight-walking default) by the planned heading.
        planning::StanceFrame est_frame = before.stance;
        if (params.heading_from_estimator) est_frame.heading_rad = heading_now;
        const Eigen::Vector2d dcm_world =
            ref + est_frame.vectorToWorld({est.dcm_m[0], est.dcm_m[1]});
        // Deviation from the LIPM's nominal DCM at this time of the step, stance frame.
        const double t_in_step = t - before.step_start_time_s;
        const double phase01 = t_in_step / before.nominal.duration_s;
        const Eigen::Vector2d deviation =
            before.stance.toLocal(dcm_world) -
            planning::nominalDcm(before.nominal, planner.omega(), t_in_step);
        const Eigen::Vector2d expected = limit_cycle_.expected(before.stance_foot, phase01);
        limit_cycle_.learn(before.stance_foot, phase01, deviation);
        const planning::StepPlan& p = planner.update(
            t, dcm_world - before.stance.vectorToWorld(expected), velocity, yawRate());
        const auto& a = p.adaptation;

        plan.valid = true;
        plan.support_foot = p.stance_foot == Foot::kLeft ? 0 : 1;
        plan.step_index = p.step_index;
        plan.qp_status = static_cast<int8_t>(a.status);
        plan.time_in_step_s = p.time_in_step_s;
        plan.step_duration_s = a.step_duration_s;
        plan.time_to_touchdown_s = a.time_to_touchdown_s;
        plan.landing_pos_m[0] = a.landing_local_m.x();
        plan.landing_pos_m[1] = a.landing_local_m.y();
        plan.landing_yaw_rad = p.nominal.yaw_change_rad;
        plan.dcm_offset_m[0] = a.dcm_offset_m.x();
        plan.dcm_offset_m[1] = a.dcm_offset_m.y();
        plan.nominal_step_duration_s = p.nominal.duration_s;
        plan.nominal_landing_pos_m[0] = p.nominal.landing_m.x();
        plan.nominal_landing_pos_m[1] = p.nominal.landing_m.y();
        plan.nominal_dcm_offset_m[0] = p.nominal.dcm_offset_m.x();
        plan.nominal_dcm_offset_m[1] = p.nominal.dcm_offset_m.y();
        const Eigen::Vector2d dcm_local = p.stance.toLocal(dcm_world);
        plan.measured_dcm_m[0] = dcm_local.x();
        plan.measured_dcm_m[1] = dcm_local.y();
        plan.planned_dcm_m[0] = dcm_local.x() - expected.x();
        plan.planned_dcm_m[1] = dcm_local.y() - expected.y();

        // Swing samples from now to touchdown (stance frame), from this cycle's polynomials.
        const auto& sw = planner.swingTrajectory();
        const int ns = params.planner.swing.enabled ? params.swing_samples : 0;
        plan.num_swing_samples = ns;
        plan.swing_time_s.resize(static_cast<std::size_t>(ns));
        plan.swing_pos_m.resize(static_cast<std::size_t>(ns), std::vector<double>(3, 0.0));
        for (int k = 0; k < ns; ++k) {
            const double dt = ns > 1 ? a.time_to_touchdown_s * k / (ns - 1) : 0.0;
            const double ts = p.time_in_step_s + dt;
            const Eigen::Vector2d xy =
                p.stance.toLocal({sw.segmentX().position(ts), sw.segmentY().position(ts)});
            plan.swing_time_s[static_cast<std::size_t>(k)] = dt;
            plan.swing_pos_m[static_cast<std::size_t>(k)] = {xy.x(), xy.y(),
                                                             sw.vertical().position(ts)};
        }
        n.publish("STEP_PLAN", plan);
    }

  private:
    node::Node& node_;
    const ProcessParams params_;
    planning::DcmStepPlanner planner_;
    planning::DcmLimitCycle limit_cycle_;
    est_state_t est_{};
    gait_state_t gait_{};
    walk_cmd_t walk_{};
    int64_t est_rx_ = -1, gait_rx_ = -1, walk_rx_ = -1;  // loop time of the last accepted message
    planning::SteeringTarget nav_;
    planning::SupportOdometry odometry_;
    int64_t odometry_utime_ = -1;  // EST_STATE sample the odometry last took
    double steer_yaw_rate_rad_s_ = 0.0;
    planning::SteeringOutput steering_{};
    step_plan_t plan_{};
    bool active_ = false;
    int64_t t0_us_ = -1;
};

}  // namespace

node::ProcessSpec stepPlannerSpec(const node::ProcessArgs& args) {
    const std::string name = "step_planner";
    auto cfg = node::loadProcessSection(args, name);
    auto opts = node::nodeOptions(name, args, cfg);
    const ProcessParams params = loadParams(cfg);
    cfg.finish();
    node::saveResolvedConfig(args, name, cfg);
    return {opts, [params](node::Node& n) -> std::unique_ptr<node::Process> {
                return std::make_unique<StepPlanner>(n, params);
            }};
}

}  // namespace stride::processes
