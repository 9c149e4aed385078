// Point-foot LIPM walking simulation driven by the DCM step planner (step-timing paper §IV-A):
// exact LIPM integration between events (control ticks, push start/end, touchdown),
// instantaneous support switch at the planned touchdown, control at a fixed rate. The landing
// point comes from the planner's step adaptation QP, or from the preview MPC of the paper's
// reference [13] (stride::planning::PreviewMpc), which steps at the fixed nominal timing.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "stride/planning/preview_mpc.hpp"
#include "stride/planning/step_planner.hpp"

namespace stride::lipm_bench {

struct PushParams {
    bool enabled = false;
    double start_time_s = 0.0;  ///< used when start_step < 0
    int start_step = -1;        ///< ≥ 0: the push starts at the touchdown that begins this step
    double duration_s = 0.1;
    Eigen::Vector2d force_n = Eigen::Vector2d::Zero();  ///< world frame
};

/// Where the landing point comes from.
enum class Stepping {
    kStepAdaptation,  ///< the step-timing paper's per-cycle QP (eq. 14), timing as configured
    kPreviewMpc,      ///< Herdt et al.'s velocity-referenced MPC, fixed timing T_nom
};
const char* toString(Stepping s);

struct LipmSimParams {
    planning::StepPlannerParams planner;
    Stepping stepping = Stepping::kStepAdaptation;
    planning::PreviewMpcParams mpc;  ///< used with Stepping::kPreviewMpc
    /// The realised DCM offsets (left stance, right stance) the "recovered" check compares the
    /// last two steps with; empty: the nominal offsets b_nom of the step adaptation. The MPC does
    /// not aim at b_nom: its own undisturbed limit cycle is the reference (maxRecoverablePush).
    std::vector<Eigen::Vector2d> reference_offsets_m;
    double mass_kg = 60.0;           ///< Table I model
    double control_rate_hz = 200.0;  ///< replanning rate (5 ms)
    double duration_s = 5.0;
    Eigen::Vector2d velocity_m_s = Eigen::Vector2d(1.0, 0.0);
    stride::common::Side first_stance = stride::common::Side::kLeft;
    PushParams push;
    /// Fallen when the DCM is this far from the stance foot (no bounded step sequence can
    /// capture it: the nominal gait keeps it within ≈ 0.5 m).
    double fall_dcm_distance_m = 1.5;
    /// Recovered when not fallen and the last two steps realise b_nom and T_nom within these.
    double recovered_offset_tolerance_m = 0.01;
    double recovered_duration_tolerance_s = 0.01;
    bool record_samples = true;
};

struct SimSample {
    double time_s = 0;
    Eigen::Vector2d com_m, com_velocity_m_s, dcm_m, stance_m;
    stride::common::Side stance = stride::common::Side::kLeft;
    Eigen::Vector3d swing_m = Eigen::Vector3d::Zero();
    Eigen::Vector2d landing_target_m = Eigen::Vector2d::Zero();
    double planned_step_duration_s = 0;
    Eigen::Vector2d push_force_n = Eigen::Vector2d::Zero();
};

struct StepRecord {
    int index = 0;
    stride::common::Side stance = stride::common::Side::kLeft;
    Eigen::Vector2d stance_m = Eigen::Vector2d::Zero();
    double start_time_s = 0;
    double duration_s = 0;  ///< realised T
    double nominal_duration_s = 0;
    Eigen::Vector2d landing_local_m = Eigen::Vector2d::Zero();    ///< u_T − u0
    Eigen::Vector2d realised_offset_m = Eigen::Vector2d::Zero();  ///< ξ(T) − u_T at touchdown
    Eigen::Vector2d nominal_offset_m = Eigen::Vector2d::Zero();
    planning::StepAdaptationResult last_adaptation;  ///< last cycle of the step
    /// Bound flags OR-ed over every cycle of the step (nominal_offset_met AND-ed).
    planning::StepAdaptationResult hits;
};

struct SimResult {
    bool fallen = false;
    double fall_time_s = -1.0;
    bool recovered = false;
    double push_start_time_s = -1.0;
    std::vector<SimSample> samples;
    std::vector<StepRecord> steps;
    int cycles = 0;
    int qp_failures = 0;
    // Preview MPC (Stepping::kPreviewMpc): largest QP of the run and iterations per solve.
    int mpc_max_variables = 0, mpc_max_inequalities = 0;
    double mpc_mean_iterations = 0.0;
    // Bound activity after the push (or over the run without push), counted per step.
    int steps_length_at_bound = 0, steps_width_at_min = 0, steps_width_at_max = 0,
        steps_duration_at_min = 0, steps_duration_at_elapsed = 0, steps_offset_missed = 0;
    std::string outcome() const;  ///< one line: recovered / fell at t, and which bounds were hit
};

SimResult runLipmWalk(const LipmSimParams& params);

}  // namespace stride::lipm_bench
