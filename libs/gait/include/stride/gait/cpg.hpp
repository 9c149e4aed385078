// Central pattern generated gait, fused-angle paper §III-C.
//
// The pose is a deterministic function of the limited gait command v_g and the gait phase
// mu in (-pi, pi], updated by eq. (7), mu += pi f_g dt. Phase convention (feedback_types.hpp): the
// right leg touches down at mu = 0 and supports during (0, pi), the left leg touches down at pi.
// Each leg has its own phase phi (right: mu, left: mu + pi): touchdown at phi = 0, double support
// phi in (0, DS), single support (DS, pi), the other leg's double support (pi, pi + DS), swing
// (-pi + DS, 0).
//
// Pipeline per tick: abstract halt pose + additive waveforms (leg lifting with foot-lift trim,
// sagittal/lateral/rotational leg swing, hip swing, arm swing, leaning from v_g and from dv_g/dt,
// feedback offsets) -> soft saturation and straight-knee clamp (pose_limits.hpp, eq. 10) -> inverse
// space (+ foot position offsets of the feedback) -> joint space. All waveforms are C1 in mu and
// v_g, and everything is scaled by a C1 blend factor that ramps in over a configurable phase length
// when walking starts and out when it stops at a step boundary, so commanded positions and
// velocities are continuous at every boundary.
#pragma once

#include <algorithm>
#include <array>
#include <vector>

#include "stride/common/side.hpp"
#include "stride/gait/feedback_actions.hpp"
#include "stride/gait/feedback_virtual_slope.hpp"
#include "stride/gait/gait_command.hpp"
#include "stride/gait/halt_pose.hpp"
#include "stride/gait/pose_limits.hpp"
#include "stride/gait/pose_spaces.hpp"

namespace stride::gait {

/// Wraps to (-pi, pi].
double wrapPhase(double mu);
/// eq. (7): mu + pi f dt, wrapped.
double advancePhase(double mu, double frequency_steps_s, double dt_s);

// ---- normalised waveforms of a leg's phase phi (touchdown at 0) ---------------------------------

/// Leg swing S(phi) in [-1, 1]: +1 at touchdown (foot forward), decreasing linearly to -1 over
/// the support (0, pi + DS), then a cubic Hermite swing forward over (-pi + DS, 0) whose end
/// slopes match the support ramp (C1).
///
/// stop_advance_rad = a > 0 (the authors' engine ends its forward swing 0.25 rad before
/// touchdown at zero velocity, swingStopPhaseOffset): the Hermite swing reaches +1 at phi = -a
/// with zero slope, a quadratic over (-a, 0) eases into the support ramp, which starts at
/// touchdown with slope m = -2 / (pi + DS + a / 2) (so that ramp and ease join C1 and the ramp
/// still ends at -1). The foot is at rest at its front extreme a before touchdown and already
/// moves back with the ground when it lands. a = 0: the waveform above.
double legSwing(double phi, double double_support_rad, double stop_advance_rad = 0.0);
/// Leg lift L(phi) in [0, 1] over the swing (-pi + DS, 0), 0 elsewhere (C1). ramp_fraction = r
/// in (0, 0.5]: a half (1 - cos) rise over the first r of the swing, 1 in between, the mirrored
/// fall over the last r; the area under L is (1 - r) of the swing (r = 0.5, the plain (1 - cos)
/// bump: half; the authors' sine lift with its fillets has ~1.8x the area of the bump).
double legLift(double phi, double double_support_rad, double ramp_fraction = 0.5);
/// Support weight of a leg in [0, 1]: smoothstep 0 -> 1 over its double support (0, DS), 1 in
/// single support, 1 -> 0 over the other leg's double support (pi, pi + DS), 0 in swing (C1).
double supportWeight(double phi, double double_support_rad);

struct CpgParams {
    HaltPoseParams halt;
    CompliancePerJoint compliance;

    double frequency_steps_s = 2.0;   ///< f_g of eq. (7)
    double double_support_rad = 0.6;  ///< DS phase length (xs0/xs1 0.6 rad)

    // leg lifting (extension units: hip-ankle distance shrinks by 2 L eta)
    double step_height = 0.05;         ///< at v_g = 0
    double step_height_grad_x = 0.02;  ///< per |v_g.x|
    double step_height_grad_y = 0.02;  ///< per |v_g.y|
    double foot_lift_trim_rad = 0.0;   ///< foot angle y added while lifted (+ = toes down)
    /// Waveform candidates (issue 19 item 6), each off at its default:
    /// lift angle: leg angle y added per unit of lift extension (the paper's "angle at which the
    /// feet are lifted"; the authors' engine adds 0.75 x the lift), + = the lifted foot trails.
    double lift_angle_ratio = 0.0;
    /// Lift shape (legLift): rise / fall fraction of the swing, 0.5 = the (1 - cos) bump.
    double lift_ramp_fraction = 0.5;
    /// Forward swing ends this phase before touchdown at zero velocity (legSwing).
    double swing_stop_advance_rad = 0.0;
    /// Lateral hip angle feedback (§V-C) with the leg-extension compensation: rotating both legs
    /// by theta about +x tilts the trunk by -theta with the feet planted, which lowers the left
    /// hip (at y = +h) by h sin(theta) and raises the right one; each leg's extension changes by
    /// y_hip sin(theta) / reach (reach = 2 L: eta shortens the hip-ankle distance by 2 L eta) so
    /// that both feet stay on the ground. false: the plain hip angle.
    bool hip_angle_extension_compensation = true;

    // leg swing magnitudes per unit v_g (rad of the abstract leg angle)
    double sag_swing_grad_fwd_rad = 0.15;
    double sag_swing_grad_bwd_rad = 0.12;
    double lat_swing_grad_rad = 0.065;        ///< stepping leg swings outwards, the other follows
    double rot_swing_grad_rad = 0.10;         ///< toes out, as lateral
    double sag_swing_phase_offset_rad = 0.0;  ///< phase lead of the sagittal swing

    // hip swing: lateral trunk sway over the support foot, A sin(mu - offset)
    double hip_swing_rad = 0.035;
    double hip_swing_grad_y_rad = 0.0;  ///< extra per |v_g.y|
    double hip_swing_phase_offset_rad = 0.0;

    // arm swing: opposite to the contralateral leg
    double arm_swing_grad_rad = 0.2;

    // leaning (hip motion: legs and feet rotate together, the trunk tilts)
    double lean_grad_fwd_rad = 0.04;        ///< trunk pitch forward per v_g.x > 0
    double lean_grad_bwd_rad = 0.01;        ///< per v_g.x < 0 (backwards lean)
    double lean_acc_grad_x_rad_s = 0.1;     ///< pitch per unit dv_g.x/dt
    double lean_acc_grad_y_rad_s = 0.0;     ///< roll per unit dv_g.y/dt
    double lean_acc_time_constant_s = 0.1;  ///< low-pass of dv_g/dt (keeps leaning C1)

    // start / stop
    // The blends as the kid's group has always run them (π and 2π to six digits, from
    // config/processes.yaml before it stopped repeating the defaults): the same JOINT_CMD.
    double start_blend_phase_rad = 3.14159;  ///< blend-in length (one step)
    /// Blend-out length, from a step boundary: two steps, a gentler halt after fast or turning
    /// walking.
    double stop_blend_phase_rad = 6.28318;
    double stopping_gcv_norm = 0.02;  ///< |v_g| below which stopping may begin
    /// |v_g.y| (then |v_g.z|) at the start above which the leg leading in that direction steps
    /// first: a command map trim (a few hundredths) is no direction of motion. The first leg
    /// sets the gait's left/right asymmetry: walking backward it flipped the yaw drift from
    /// +0.007 (left first) to -0.0105 rad/s (right first).
    double start_leg_deadband = 0.05;

    GaitCommandLimiterParams command;
    /// Soft saturation of the final abstract pose and of the CoM shift (eq. 10), straight knee.
    PoseLimitParams limits;
    /// Smoothing width of |x| (C1 near 0) for magnitudes that use |v_g|.
    double abs_smoothing = 0.02;

    // start_leg_deadband and abs_smoothing are not configurable (not read today).
    template <class V>
    void describe(V& v) {
        v.section("halt_pose", halt);
        v.section("compliance", compliance);
        v.param("frequency_steps_s", frequency_steps_s, {0.2, 4.0}, "steps/s", "f_g, eq. (7)");
        v.param("double_support_rad", double_support_rad, {0.0, 2.0}, "rad", "DS phase length");
        v.param("step_height", step_height, {0.0, 0.3}, "1", "leg lift at v_g = 0");
        v.param("step_height_grad_x", step_height_grad_x, {0.0, 0.3}, "1", "lift per |v_g.x|");
        v.param("step_height_grad_y", step_height_grad_y, {0.0, 0.3}, "1", "lift per |v_g.y|");
        v.param("foot_lift_trim_rad", foot_lift_trim_rad, {-0.3, 0.3}, "rad",
                "foot pitch while lifted, + = toes down");
        v.param("lift_angle_ratio", lift_angle_ratio, {-2.0, 2.0}, "rad",
                "leg angle y per unit lift extension, + = lifted foot trails");
        v.param("lift_ramp_fraction", lift_ramp_fraction, {0.05, 0.5}, "1",
                "lift rise/fall fraction of the swing (0.5: (1 - cos) bump)");
        v.param("swing_stop_advance_rad", swing_stop_advance_rad, {0.0, 0.8}, "rad",
                "forward swing ends this phase before touchdown, at rest");
        v.flag("hip_angle_extension_compensation", hip_angle_extension_compensation,
               "leg extensions follow the hip roll");
        v.param("sag_swing_grad_fwd_rad", sag_swing_grad_fwd_rad, {0.0, 0.6}, "rad",
                "sagittal swing per v_g.x > 0");
        v.param("sag_swing_grad_bwd_rad", sag_swing_grad_bwd_rad, {0.0, 0.6}, "rad",
                "sagittal swing per v_g.x < 0");
        v.param("lat_swing_grad_rad", lat_swing_grad_rad, {0.0, 0.5}, "rad",
                "lateral swing per |v_g.y|");
        v.param("rot_swing_grad_rad", rot_swing_grad_rad, {0.0, 0.8}, "rad",
                "rotational swing per |v_g.z|");
        v.param("sag_swing_phase_offset_rad", sag_swing_phase_offset_rad, {-1.0, 1.0}, "rad",
                "phase lead of the sagittal swing");
        v.param("hip_swing_rad", hip_swing_rad, {0.0, 0.3}, "rad", "hip swing at v_g = 0");
        v.param("hip_swing_grad_y_rad", hip_swing_grad_y_rad, {0.0, 0.3}, "rad",
                "extra hip swing per |v_g.y|");
        v.param("hip_swing_phase_offset_rad", hip_swing_phase_offset_rad, {-1.5, 1.5}, "rad",
                "phase lead of the hip swing");
        v.param("arm_swing_grad_rad", arm_swing_grad_rad, {0.0, 1.0}, "rad", "arm swing per v_g.x");
        v.param("lean_grad_fwd_rad", lean_grad_fwd_rad, {-0.3, 0.3}, "rad",
                "trunk pitch per v_g.x > 0");
        v.param("lean_grad_bwd_rad", lean_grad_bwd_rad, {-0.3, 0.3}, "rad",
                "trunk pitch per v_g.x < 0");
        v.param("lean_acc_grad_x_rad_s", lean_acc_grad_x_rad_s, {-1.0, 1.0}, "rad s",
                "pitch per unit dv_g.x/dt");
        v.param("lean_acc_grad_y_rad_s", lean_acc_grad_y_rad_s, {-1.0, 1.0}, "rad s",
                "roll per unit dv_g.y/dt");
        v.param("lean_acc_time_constant_s", lean_acc_time_constant_s, {0.0, 2.0}, "s",
                "low-pass of dv_g/dt");
        v.param("start_blend_phase_rad", start_blend_phase_rad, {0.1, 20.0}, "rad",
                "blend-in length");
        v.param("stop_blend_phase_rad", stop_blend_phase_rad, {0.1, 20.0}, "rad",
                "blend-out length from a step boundary");
        v.param("stopping_gcv_norm", stopping_gcv_norm, {0.0, 0.5}, "1",
                "|v_g| below which stopping may begin");
        v.section("command", command);
        // eq. (10) soft saturation of the final abstract pose and the knee clamp.
        v.section("pose_limits", limits);
    }
};

/// Everything the feedback adds (zero: open loop).
struct CpgFeedbackInput {
    CorrectivePoseOffsets offsets;
    double support_fade_left = 0.0, support_fade_right = 0.0;
    double frequency_delta_steps_s = 0.0;  ///< timing feedback
    /// Virtual slope (§V-E): height difference (m) between the front and rear swing extremes;
    /// each foot is raised by VirtualSlope::footHeightOffset (never lowered: only the end of the
    /// swing the tilt brings closer to the ground is lifted).
    VirtualSlopeOutput virtual_slope;
    /// Step adjustment (capture steps, or the step planner's adapted location): added to the
    /// limited gait command for the swing waveforms only (not the limiter, not the leaning), so
    /// the step size follows it from this tick on. Blended in with the walking blend.
    GaitCommand step_gcv_offset;
};

enum class CpgState { Standing, Starting, Walking, Stopping };

struct CpgOutput {
    JointPose joint;        ///< commanded joint pose
    AbstractPose abstract;  ///< the abstract pose before conversion (for logs and tests)
    InverseLegPose left_foot, right_foot;
    double support_coeff_left = 0.5, support_coeff_right = 0.5;
    double phase_rad = 0.0;
    double frequency_steps_s = 0.0;
    double blend = 0.0;  ///< 0 halt .. 1 walking
    bool walking = false;
    common::Side support_foot = common::Side::kLeft;  ///< the leg with the larger support weight
    GaitCommand gcv;                                  ///< limited gait command
    CpgState state = CpgState::Standing;
    /// The intended sagittal trunk lean (rad, forward > 0) applied at the hips: velocity and
    /// acceleration leaning. The trunk's fused pitch follows it.
    double lean_pitch_rad = 0.0;
};

class Cpg {
  public:
    /// `left` and `right` must outlive the Cpg (inverse <-> joint conversions).
    Cpg(const CpgParams& p, const model::LegKinematics& left, const model::LegKinematics& right);

    /// walk: whether the operator wants to walk (false: stop at the next step boundary once v_g
    /// has decayed); target: unlimited gait command. Advances by dt_s.
    const CpgOutput& update(bool walk, const GaitCommand& target, double dt_s,
                            const CpgFeedbackInput& fb = {});
    const CpgOutput& output() const { return out_; }
    const CpgParams& params() const { return p_; }
    /// Standing in the halt pose, phase 0.
    void reset();

    /// The pose for a given phase, command, blend factor and lean (the deterministic part).
    AbstractPose abstractPose(double mu, const GaitCommand& g, double blend, double lean_x_rad,
                              double lean_y_rad, const CpgFeedbackInput& fb) const;

  private:
    double sabs(double x) const;

    CpgParams p_;
    const model::LegKinematics* left_;
    const model::LegKinematics* right_;
    AbstractPose halt_;
    GaitCommandLimiter limiter_;
    CpgState state_ = CpgState::Standing;
    double mu_ = 0.0;
    double blend_progress_ = 0.0;                   ///< phase advanced since the blend started
    double lean_rate_x_ = 0.0, lean_rate_y_ = 0.0;  ///< low-passed dv_g/dt
    CpgOutput out_;
};

}  // namespace stride::gait
