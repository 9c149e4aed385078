// The step planner beside a gait: the step-timing paper's DCM planner (DcmStepPlanner, stage 1 at
// every step start, stage 2 every cycle) driven by what a walking robot measures.
//
//   - walking starts with reset() on the support foot the gait's phase gives (the estimator's
//     without a gait), in a world frame at that stance foot;
//   - support switching (`switch_on_gait_phase`): when the gait's phase enters the other foot's
//     support (touchdown at mu = 0 right, mu = π left, supportFootFromPhase); without a walking
//     gait, or with the option off, at the planned touchdown (the LIPM's rule). Each new stance
//     foot is placed at the planned landing point;
//   - the measured DCM is relative to the estimator's support foot: the planner's stance foot or,
//     when the estimator already switched (or has not yet), the swing foot's desired position;
//     it is turned into the world by the measured trunk yaw (`heading_from_estimator`) or by the
//     planned heading (straight walking);
//   - limit cycle: the planner plans on the measured DCM minus the gait's learned deviation from
//     the LIPM's nominal DCM at this phase of the step (DcmLimitCycle), so the undisturbed plan is
//     nominal and only disturbances are answered;
//   - step model: the deviation left after the limit cycle is scaled from the LIPM's step-to-step
//     gain to the gait's own, fitted online (DcmStepModel), so the plan answers a deviation as
//     much as this gait's DCM will carry it to the touchdown;
//   - deadband (off by default): the step model acts on the residual through a smooth deadband
//     (DcmDeadband, fused-angle paper eq. 11), so the gait's own scatter about its limit cycle
//     is not answered;
//   - walking direction: q0 of eq. (39), the mean yaw of the two feet (SupportOdometry, from the
//     estimator's stance foot orientation) or, `steering.q0_from_feet` off, the trunk yaw (they
//     differ by the hip yaws: 0.56° RMS at the touchdowns of the kid's S11 door run). With
//     heading_from_estimator, q0 at the touchdown is the new step frame's heading;
//   - steering (steering paper §7): at each step start the saturated direction error from the
//     feet's midpoint (SupportOdometry) and q0 is that step's yaw change, replacing the commanded
//     yaw rate; a destination once reached stays reached (no more turns) until another target;
//   - swing samples: `swing_samples` points of this cycle's swing polynomials from now to the
//     touchdown, in the stance frame (z above the stance sole).
#pragma once

#include <Eigen/Core>

#include <vector>

#include "stride/planning/dcm_deadband.hpp"
#include "stride/planning/dcm_limit_cycle.hpp"
#include "stride/planning/steering.hpp"
#include "stride/planning/step_planner.hpp"
#include "stride/planning/support_odometry.hpp"

namespace stride::planning {

/// The kid robot's planner (0.9 m tall, CoM 0.45 m high, 0.44 m legs; the library's defaults are
/// the step-timing paper's 1.6 m, 60 kg robot): Table I scaled by leg length (L, W) and by
/// sqrt(z0) (T).
inline StepPlannerParams kidRobotStepPlanner() {
    StepPlannerParams p;
    p.lipm.com_height_m = 0.45;  // z0 (paper 0.8 m): omega0 = 4.67 rad/s
    // l_p, the nominal foot separation: the hips are 0.11 m apart, but the 0.13 m wide feet
    // (centre 12 mm outward) touch below 0.106 m.
    p.nominal.pelvis_width_m = 0.15;
    auto& l = p.nominal.limits;
    l.step_length_min_m = -0.15;  // L_min (paper -0.5; ~1/3 of the 0.44 m leg)
    l.step_length_max_m = 0.15;   // L_max (paper 0.5)
    l.step_width_min_m = 0.11;    // W_min: feet 4 mm apart (paper 0.1)
    l.step_width_max_m = 0.26;    // W_max (paper 0.4, 2 l_p)
    l.step_duration_min_s = 0.3;  // T_min (paper 0.2 s; servo bandwidth of the kid's legs)
    // T_max (paper 0.8 s ~ sqrt(0.45 / 0.8) scaled 0.6); with [0.3, 0.7] stage 1 gives
    // T_nom = 0.5 s (the CPG's 2 steps/s) for forward walking up to L_max / 0.7 = 0.21 m/s.
    l.step_duration_max_s = 0.7;
    p.swing.apex_height_m = 0.05;  // Z_des at T/2 (the CPG's step_height)
    p.swing.max_height_m = 0.08;   // Z_max of eq. (17)
    return p;
}

/// Stage 2's weights and margins (StepAdaptationParams, eq. 14), described for the config.
struct StepAdaptationDescription {
    StepAdaptationParams& p;
    template <class V>
    void describe(V& v) {
        v.flag("timing_adaptation_enabled", p.timing_adaptation_enabled, "adapt T");
        v.flag("location_adaptation_enabled", p.location_adaptation_enabled, "adapt u_T");
        v.param("weight_step_x", p.weight_step_x, {1e-6, 1e9}, "1/m^2", "alpha1");
        v.param("weight_step_y", p.weight_step_y, {1e-6, 1e9}, "1/m^2", "alpha2");
        v.param("weight_tau", p.weight_tau, {1e-6, 1e9}, "", "alpha3 (tau = exp(omega0 T))");
        v.param("weight_offset_x", p.weight_offset_x, {1e-6, 1e9}, "1/m^2", "alpha4, on b");
        v.param("weight_offset_y", p.weight_offset_y, {1e-6, 1e9}, "1/m^2", "alpha5, on b");
        v.param("min_time_to_touchdown_s", p.min_time_to_touchdown_s, {0.0, 1.0}, "s",
                "T >= t + this: never land in the past");
        v.param("offset_tolerance_m", p.offset_tolerance_m, {0.0, 1.0}, "m",
                "|b - b_nom| above this: the nominal offset reported as not met");
    }
};

struct GaitStepPlannerParams {
    StepPlannerParams planner = kidRobotStepPlanner();
    bool switch_on_gait_phase = true;  ///< false: at the planned touchdown (timer)
    int swing_samples = 10;            ///< swing foot samples from now to touchdown
    DcmLimitCycleParams limit_cycle;
    DcmStepModelParams step_model;
    DcmDeadbandParams deadband;
    bool heading_from_estimator = false;  ///< step frames from q0, the DCM by the trunk yaw
    bool steering_enabled = false;        ///< needs heading_from_estimator (q0 is measured)
    /// q0 of eq. (39) from the feet's yaws; false: the trunk yaw.
    bool q0_from_feet = true;
    /// Steps between a planned turn and the feet's yaw showing it (the gait's command limiter and
    /// the two-feet mean of eq. 39): the steering acts on q0 plus the planned turns of that many
    /// previous steps, the walking direction predicted once they are walked (a Smith predictor
    /// on the per-step turn). 0: on q0 as measured.
    int steering_lag_steps = 0;
    static constexpr int kMaxSteeringLagSteps = 4;
    SteeringParams steering;

    /// The numbers and flags (switch_on_gait_phase and the nominal step's lateral timing bound
    /// are enumerations in the config: read by the process).
    template <class V>
    void describe(V& v) {
        v.param("swing_samples", swing_samples, {0, 100}, "", "swing samples in STEP_PLAN");
        v.flag("heading_from_estimator", heading_from_estimator,
               "each step's frame from the measured walking direction q0 at touchdown "
               "(steering.q0_from_feet), the DCM turned by the trunk yaw; false: the planned "
               "heading");
        v.section("limit_cycle", limit_cycle);
        v.section("step_model", step_model);
        v.section("deadband", deadband);
        v.section("lipm", planner.lipm);
        v.section("nominal", planner.nominal);
        StepAdaptationDescription adaptation{planner.adaptation};
        v.section("adaptation", adaptation);
        v.section("swing", planner.swing);
        Steering st{steering_enabled, q0_from_feet, steering_lag_steps, steering};
        v.section("steering", st);
    }

  private:
    struct Steering {
        bool& enabled;
        bool& q0_from_feet;
        int& lag_steps;
        SteeringParams& p;
        template <class V>
        void describe(V& v) {
            v.flag("enabled", enabled, "NAV_GOAL -> per-step turn (steering paper §7)");
            v.flag("q0_from_feet", q0_from_feet,
                   "q0 (eq. 39) and the step frames' heading from the mean yaw of the feet; "
                   "false: the trunk yaw");
            v.param("lag_steps", lag_steps, {0, kMaxSteeringLagSteps}, "steps",
                    "steer on q0 plus the planned turns of this many previous steps (the gait's "
                    "lag from a planned turn to the feet's yaw)");
            p.describe(v);
        }
    };
};

/// Throws std::invalid_argument for inconsistent parameters (steering without the measured
/// heading, a negative sample count).
void validate(const GaitStepPlannerParams& p);

struct GaitStepPlannerInput {
    double time_s = 0.0;
    bool walking = false;        ///< a fresh command to walk
    bool have_estimate = false;  ///< a fresh state estimate (the fields below)
    bool new_estimate = false;   ///< the estimate is a sample not given before (odometry)
    common::Side estimate_support = common::Side::kLeft;
    Eigen::Vector2d dcm_m = Eigen::Vector2d::Zero();  ///< relative to estimate_support, yaw frame
    Eigen::Vector2d com_m = Eigen::Vector2d::Zero();  ///< relative to estimate_support, yaw frame
    double yaw_rad = 0.0;                             ///< trunk yaw, world
    double support_foot_yaw_rad = 0.0;                ///< estimate_support foot's yaw, world
    bool gait_walking = false;  ///< a fresh gait state that walks (its phase tells touchdowns)
    double gait_phase_rad = 0.0;
    Eigen::Vector2d velocity_m_s = Eigen::Vector2d::Zero();  ///< commanded, heading frame
    double yaw_rate_rad_s = 0.0;                             ///< commanded
    SteeringTarget target;                                   ///< steering target (mode kNone: none)
};

enum class GaitStepPlannerStatus {
    kStanding,        ///< no command to walk: no plan
    kNoEstimate,      ///< walking without a fresh estimate: no plan
    kWalkingOnTimer,  ///< switch_on_gait_phase, but the gait does not walk: timer switching
    kWalking,
    kSteering,
    kDestinationReached,
};
const char* toString(GaitStepPlannerStatus s);

struct GaitStepPlannerOutput {
    bool valid = false;  ///< a plan this cycle (walking with an estimate)
    GaitStepPlannerStatus status = GaitStepPlannerStatus::kStanding;
    bool steered_step = false;           ///< a new step was steered this cycle
    double walking_direction_rad = 0.0;  ///< q0 (eq. 39, or the trunk yaw), world
    StepPlan plan;                       ///< valid only
    /// The measured DCM and the one planned on (minus the limit cycle, the rest scaled to the
    /// gait's step model), stance frame.
    Eigen::Vector2d measured_dcm_m = Eigen::Vector2d::Zero();
    Eigen::Vector2d planned_dcm_m = Eigen::Vector2d::Zero();
    std::vector<double> swing_time_s;          ///< from now
    std::vector<Eigen::Vector3d> swing_pos_m;  ///< stance frame
};

class GaitStepPlanner {
  public:
    explicit GaitStepPlanner(const GaitStepPlannerParams& params = {});

    const GaitStepPlannerOutput& step(const GaitStepPlannerInput& in);
    const GaitStepPlannerOutput& output() const { return out_; }
    const GaitStepPlannerParams& params() const { return params_; }

  private:
    void steerStep(const GaitStepPlannerInput& in, double heading_rad, double step_duration_s);
    double yawRate(const GaitStepPlannerInput& in) const;
    void sampleSwing();

    GaitStepPlannerParams params_;
    DcmStepPlanner planner_;
    DcmLimitCycle limit_cycle_;
    DcmStepModel step_model_;
    DcmDeadband deadband_;
    // The last cycle's deviation from the limit cycle: d(T) of the step model at the touchdown.
    Eigen::Vector2d last_residual_m_ = Eigen::Vector2d::Zero();
    bool have_last_residual_ = false;
    SupportOdometry odometry_;
    bool active_ = false;
    bool steer_on_ = false;
    double steer_yaw_rate_rad_s_ = 0.0;
    SteeringOutput steering_;
    /// The planned steering turns of the last steps, newest first (steering_lag_steps of them
    /// count as not yet walked).
    double recent_turns_rad_[GaitStepPlannerParams::kMaxSteeringLagSteps] = {};
    bool reached_destination_ = false;  ///< the destination below was reached: no more turning
    Eigen::Vector2d reached_destination_m_ = Eigen::Vector2d::Zero();
    GaitStepPlannerOutput out_;
};

}  // namespace stride::planning
