// Stage 1 of the step-timing paper (§II-B): nominal step length, width, duration and DCM offset
// from the desired walking velocity and the step bounds, eq. (6)–(10).
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "stride/common/side.hpp"

namespace stride::planning {

/// Transition alias: the side type is common::Side (side.hpp).

/// Bounds on the landing point relative to the stance foot (stance frame) and on the step
/// duration. Defaults: Table I of the step-timing paper.
struct StepLimits {
    double step_length_min_m = -0.5;  ///< L_min, forward displacement u_x
    double step_length_max_m = 0.5;   ///< L_max
    /// W bounds the lateral foot separation |u_y|; the side is mirrored by the stance foot
    /// (left stance: u_y ∈ [−W_max, −W_min], right stance: u_y ∈ [W_min, W_max]), so the swing
    /// foot never crosses the stance foot closer than W_min.
    double step_width_min_m = 0.1;     ///< W_min
    double step_width_max_m = 0.4;     ///< W_max
    double step_duration_min_s = 0.2;  ///< T_min
    double step_duration_max_s = 0.8;  ///< T_max
};

/// How the lateral velocity bounds the nominal duration in eq. (7).
enum class LateralTimingBound : std::uint8_t {
    /// The per-step lateral drift W_nom = v_y T is added to the pelvis width l_p on one step and
    /// subtracted on the next, so both separations l_p ± W_nom must lie in [W_min, W_max]:
    /// |v_y| T ≤ min(W_max − l_p, l_p − W_min). Consistent with the bounds of eq. (14).
    kFootSeparation,
    /// Eq. (7) as printed: W_min / |v_y| ≤ T ≤ W_max / |v_y| (the drift itself in [W_min, W_max]).
    kPaperEq7,
};

struct NominalStepParams {
    StepLimits limits;
    double pelvis_width_m = 0.2;  ///< l_p, default lateral foot separation (§IV-A: 20 cm)
    LateralTimingBound lateral_timing_bound = LateralTimingBound::kFootSeparation;

    /// The numbers (lateral_timing_bound is an enumeration: read by its user).
    template <class V>
    void describe(V& v) {
        v.param("pelvis_width_m", pelvis_width_m, {0.0, 1.0}, "m", "l_p, nominal foot separation");
        v.param("step_length_min_m", limits.step_length_min_m, {-2.0, 0.0}, "m", "L_min");
        v.param("step_length_max_m", limits.step_length_max_m, {0.0, 2.0}, "m", "L_max");
        v.param("step_width_min_m", limits.step_width_min_m, {0.0, 2.0}, "m", "W_min");
        v.param("step_width_max_m", limits.step_width_max_m, {0.0, 2.0}, "m", "W_max");
        v.param("step_duration_min_s", limits.step_duration_min_s, {0.01, 5.0}, "s", "T_min");
        v.param("step_duration_max_s", limits.step_duration_max_s, {0.01, 5.0}, "s", "T_max");
    }
};

struct NominalStep {
    double duration_s = 0.0;  ///< T_nom, eq. (9)
    double tau = 1.0;         ///< τ_nom = e^{ω0 T_nom}, eq. (12)
    double length_m = 0.0;    ///< L_nom = v_x T_nom
    double width_m = 0.0;     ///< W_nom = v_y T_nom (lateral drift per step)
    /// Nominal landing point in the stance frame: (L_nom, ∓l_p + W_nom), − for left stance.
    Eigen::Vector2d landing_m = Eigen::Vector2d::Zero();
    /// Nominal DCM offset b = ξ_T − u_T at the end of this step, eq. (10).
    Eigen::Vector2d dcm_offset_m = Eigen::Vector2d::Zero();
    /// Rotation of the step frame over this step, ψ = ω_z T_nom: the next stance frame's heading
    /// relative to this one, and the swing foot's landing yaw.
    double yaw_change_rad = 0.0;
    double duration_lower_bound_s = 0.0;  ///< B_l, eq. (8)
    double duration_upper_bound_s = 0.0;  ///< B_u, eq. (8)
    /// False when B_l > B_u: the velocity cannot be reached within the bounds; T_nom is then
    /// clamped to [T_min, T_max] and L_nom / W_nom saturated (the achieved velocity is lower).
    bool velocity_feasible = true;
};

/// Stage 1 for a step on `stance` with desired velocity (v_x, v_y) in the stance (heading) frame
/// and yaw rate ω_z. For a velocity component of zero its bound is ignored, as in the paper; for
/// negative velocities the interval is derived from v T ∈ [min, max] (eq. 7 assumes v > 0).
/// Turning (not in the paper, which walks straight): the body moves with (v_x, v_y) in a frame
/// that rotates at ω_z, so over T it travels d = ∫₀ᵀ R(ω_z t) v dt, and the swing foot lands at
/// the pelvis width beside the body in the frame rotated by ψ = ω_z T:
///   landing = c₀ + d + R(ψ) c₀,  c₀ = (0, ∓l_p/2) (the body centre seen from the stance foot),
/// which is (L_nom, ∓l_p + W_nom) for ψ = 0. The landing is held within the step bounds of this
/// stance frame; the DCM offset of eq. (10) is that of the straight step turned by R(ψ) (the
/// periodic gait repeats in the rotating frame, so b is the same relative to each new foot).
NominalStep computeNominalStep(const NominalStepParams& params, double omega,
                               const Eigen::Vector2d& velocity_m_s, common::Side stance,
                               double yaw_rate_rad_s = 0.0);

}  // namespace stride::planning
