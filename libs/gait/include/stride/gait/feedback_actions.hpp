// Fused feedback vector e (eq. 8), corrective action gains matrix K_a and activations u_a = K_a e
// (eq. 9), and the mapping of activations to pose offsets in the project frame (fused-angle paper
// §V, Fig. 2). The virtual slope is separate (feedback_virtual_slope.hpp).
//
// The paper writes K_a as 5x6 with each of the 5 actions having a lateral and a sagittal part;
// here the 10 activations are listed explicitly, so K_a is 10x6.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string_view>

#include "stride/gait/feedback_types.hpp"

namespace stride::gait {

/// e = [e_Px e_Py e_Ix e_Iy e_Dx e_Dy]^T, eq. (8): x = lateral, y = sagittal.
struct FusedFeedbackVector {
    AxisPair p, i, d;

    Eigen::Matrix<double, 6, 1> vector() const;
};

/// Index of an entry of e.
enum class FeedbackTerm : std::size_t { PLat = 0, PSag, ILat, ISag, DLat, DSag };
inline constexpr std::size_t kFeedbackTerms = 6;

/// The corrective actions (Fig. 2). Activation units: rad for angles, m for the CoM shift.
/// Positive activation = tilts the robot towards negative fused angle (backwards for *Sag, to the
/// left for *Lat); see toPoseOffsets() for what is moved.
enum class CorrectiveAction : std::size_t {
    ArmAngleLat = 0,
    ArmAngleSag,
    HipAngleLat,
    HipAngleSag,
    FootAngleCtsLat,
    FootAngleCtsSag,
    SupportFootAngleLat,
    SupportFootAngleSag,
    ComShiftLat,
    ComShiftSag,
};
inline constexpr std::size_t kCorrectiveActions = 10;

std::string_view name(CorrectiveAction a);
std::string_view name(FeedbackTerm t);

using CorrectiveGainMatrix = Eigen::Matrix<double, 10, 6>;

/// K_a defaults, after the tuned xs1 config: arm angle sagittal from P (2.1) and D (2.4), CoM
/// shift from I on both axes (0.05 m per rad·s = upstream 0.5 x 1e-3 per 100 Hz cycle). All other
/// paths zero (the paper names P/D -> arm, support foot, hip; I -> mainly CoM shift, also
/// continuous foot angle, arm, hip).
CorrectiveGainMatrix defaultCorrectiveGains();

struct CorrectiveActionParams {
    bool enabled = true;
    CorrectiveGainMatrix gains = defaultCorrectiveGains();
    /// Per-action switch; a disabled action has exactly zero activation.
    std::array<bool, kCorrectiveActions> action_enabled = {true, true, true, true, true,
                                                           true, true, true, true, true};

    /// walking_control.feedback.actions: `enabled`; the gains (by action and term) and the
    /// `disabled` list are read by name in walking_control's feedback_config.
    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled, "corrective actions u_a = K_a e, eq. (9)");
    }
};

/// Activations u_a of the corrective actions.
struct CorrectiveActions {
    std::array<double, kCorrectiveActions> u{};

    double operator[](CorrectiveAction a) const { return u[static_cast<std::size_t>(a)]; }
    double& operator[](CorrectiveAction a) { return u[static_cast<std::size_t>(a)]; }
};

/// u_a = K_a e (eq. 9), with the enable switches applied.
class CorrectiveActionMixer {
  public:
    explicit CorrectiveActionMixer(const CorrectiveActionParams& p = {}) : p_(p) {}

    CorrectiveActions compute(const FusedFeedbackVector& e) const;
    double gain(CorrectiveAction a, FeedbackTerm t) const {
        return p_.gains(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(t));
    }
    void setGain(CorrectiveAction a, FeedbackTerm t, double g) {
        p_.gains(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(t)) = g;
    }
    const CorrectiveActionParams& params() const { return p_; }

  private:
    CorrectiveActionParams p_;
};

/// Pose offsets the gait adds, in the project frame (rotations right-handed about the trunk axes,
/// positions in the trunk frame). With positive activations:
///   arm_angle_x/y:  abstract arm angle of BOTH arms in the same sense (not mirrored): +y swings
///   the
///                   arms backwards (reaction tilts the robot back), +x swings them to the left.
///   hip_angle_x/y:  added to the abstract leg angle AND foot angle of both legs, i.e. a pure hip
///                   rotation: the legs rotate about +y/+x relative to the trunk, so with the feet
///                   on the ground the trunk tilts back / to the left. (The gait compensates the
///                   lateral hip height difference through the leg extensions:
///                   CpgParams::hip_angle_extension_compensation.)
///   foot_angle_x/y: continuous abstract foot angle offset of both feet: +y puts the toes down
///                   (robot leans back), +x puts the right foot edges down (robot leans left).
///   support_foot_angle_x/y: as foot_angle, for the support foot only, times supportFootFade().
///   foot_pos_x/y_m: inverse-space foot position offset of both feet; the CoM shift activation
///                   moves the CoM relative to the feet backwards / to the left, so the feet move
///                   forwards (+x) / to the right (-y).
struct CorrectivePoseOffsets {
    double arm_angle_x_rad = 0.0, arm_angle_y_rad = 0.0;
    double hip_angle_x_rad = 0.0, hip_angle_y_rad = 0.0;
    double foot_angle_x_rad = 0.0, foot_angle_y_rad = 0.0;
    double support_foot_angle_x_rad = 0.0, support_foot_angle_y_rad = 0.0;
    double foot_pos_x_m = 0.0, foot_pos_y_m = 0.0;
};

CorrectivePoseOffsets toPoseOffsets(const CorrectiveActions& u);

/// Support foot angle fade (§V, "Support foot angle"). The support-foot offsets are applied only
/// in the expected single support phase of a leg: faded in linearly once the double support after
/// its touchdown is over (the leg is fully extended and loaded), faded out linearly to reach zero
/// when the other leg touches down, before this leg starts to retract. With the phase convention of
/// feedback_types.hpp the right leg's window is [mu_ds, pi] and the left leg's [mu_ds - pi, 0], so
/// the two feet are never faded in at the same time. Defaults: mu_ds 0.6 rad (xs0/xs1), fade 0.5
/// rad (upstream basicFootAnglePhaseLen), clamped to half the window.
struct SupportFootFadeParams {
    double double_support_phase_rad = 0.6;
    double fade_phase_rad = 0.5;

    template <class V>
    void describe(V& v) {
        v.param("double_support_phase_rad", double_support_phase_rad, {0.0, 3.2}, "rad", "");
        v.param("fade_phase_rad", fade_phase_rad, {0.0, 3.2}, "rad", "");
    }
};

/// Fade factor in [0, 1] of a leg's support foot angle offsets at gait phase mu (any real value,
/// wrapped to (-pi, pi]).
double supportFootFade(Leg leg, double mu, const SupportFootFadeParams& p = {});

}  // namespace stride::gait
