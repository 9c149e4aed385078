#include "stride/gait/cpg.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "stride/gait/feedback_virtual_slope.hpp"

namespace stride::gait {

namespace {

/// Phase since touchdown in [0, 2 pi).
double sinceTouchdown(double phi) {
    phi = wrapPhase(phi);
    return phi >= 0.0 ? phi : phi + 2.0 * std::numbers::pi;
}
}  // namespace

double wrapPhase(double mu) {
    mu = std::remainder(mu, 2.0 * std::numbers::pi);  // [-pi, pi]
    return mu <= -std::numbers::pi ? mu + 2.0 * std::numbers::pi : mu;
}

double advancePhase(double mu, double frequency_steps_s, double dt_s) {
    return wrapPhase(mu + std::numbers::pi * frequency_steps_s * dt_s);  // eq. (7)
}

namespace {
// Cubic Hermite on s in [0, 1] from y0 (slope m0) to y1 (slope m1), slopes per unit s.
double hermite(double s, double y0, double m0, double y1, double m1) {
    const double s2 = s * s, s3 = s2 * s;
    return y0 * (2 * s3 - 3 * s2 + 1) + m0 * (s3 - 2 * s2 + s) + y1 * (-2 * s3 + 3 * s2) +
           m1 * (s3 - s2);
}
}  // namespace

double legSwing(double phi, double ds, double stop_advance) {
    const double t = sinceTouchdown(phi);
    const double support_len = std::numbers::pi + ds;
    if (stop_advance > 0.0) {
        // See cpg.hpp: ramp from touchdown with slope m, ease (-a, 0), Hermite to +1 at -a.
        const double a = stop_advance;
        const double m = -2.0 / (support_len + 0.5 * a);
        const double s0 = 1.0 + 0.5 * m * a;  // value at touchdown
        if (t <= support_len) return s0 + m * t;
        const double to_touchdown = 2.0 * std::numbers::pi - t;  // in (0, pi - DS)
        if (to_touchdown <= a) {
            // S(u) = 1 + m u^2 / (2 a), u = a - to_touchdown: slope 0 at -a, m at touchdown.
            const double u = a - to_touchdown;
            return 1.0 + 0.5 * m * u * u / a;
        }
        const double len = std::numbers::pi - ds - a;
        return hermite((t - support_len) / len, -1.0, m * len, 1.0, 0.0);
    }
    const double m = -2.0 / support_len;  // slope of the support ramp, per rad
    if (t <= support_len) return 1.0 - 2.0 * t / support_len;
    // Cubic Hermite from -1 to +1 with the ramp's slope at both ends (C1 joins).
    const double len = std::numbers::pi - ds;
    return hermite((t - support_len) / len, -1.0, m * len, 1.0, m * len);
}

double legLift(double phi, double ds, double ramp_fraction) {
    const double t = sinceTouchdown(phi);
    const double support_len = std::numbers::pi + ds;
    if (t <= support_len) return 0.0;
    const double s = (t - support_len) / (std::numbers::pi - ds);
    if (ramp_fraction < 0.5) {
        // Flat top: half (1 - cos) rise over [0, r], 1, mirrored fall over [1 - r, 1].
        const double r = ramp_fraction;
        const double e = std::min(s, 1.0 - s);  // distance to the nearer end of the swing
        return e >= r ? 1.0 : 0.5 * (1.0 - std::cos(std::numbers::pi * e / r));
    }
    return 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * s));
}

double supportWeight(double phi, double ds) {
    const double t = sinceTouchdown(phi);
    if (ds <= 0.0) return t <= std::numbers::pi ? 1.0 : 0.0;
    if (t <= ds) return smoothstep(t / ds);
    if (t <= std::numbers::pi) return 1.0;
    if (t <= std::numbers::pi + ds) return 1.0 - smoothstep((t - std::numbers::pi) / ds);
    return 0.0;
}

Cpg::Cpg(const CpgParams& p, const model::LegKinematics& left, const model::LegKinematics& right)
    : p_(p), left_(&left), right_(&right), halt_(haltPose(p.halt)), limiter_(p.command) {
    if (!(p.double_support_rad >= 0.0 && p.double_support_rad < std::numbers::pi))
        throw std::invalid_argument("CpgParams.double_support_rad must be in [0, pi), got " +
                                    std::to_string(p.double_support_rad));
    if (!(p.start_blend_phase_rad > 0.0) || !(p.stop_blend_phase_rad > 0.0))
        throw std::invalid_argument("CpgParams start/stop_blend_phase_rad must be > 0");
    if (!(p.frequency_steps_s > 0.0))
        throw std::invalid_argument("CpgParams.frequency_steps_s must be > 0");
    reset();
}

void Cpg::reset() {
    state_ = CpgState::Standing;
    mu_ = 0.0;
    blend_progress_ = 0.0;
    lean_rate_x_ = lean_rate_y_ = 0.0;
    limiter_.reset();
    out_ = CpgOutput{};
    out_.abstract = limitPose(halt_, p_.limits);  // what abstractPose() gives at blend 0
    out_.joint = toJoint(out_.abstract);
    out_.frequency_steps_s = p_.frequency_steps_s;
}

double Cpg::sabs(double x) const {
    const double e = p_.abs_smoothing;
    return e > 0.0 ? std::sqrt(x * x + e * e) - e : std::fabs(x);
}

AbstractPose Cpg::abstractPose(double mu, const GaitCommand& g, double b, double lean_x,
                               double lean_y, const CpgFeedbackInput& fb) const {
    AbstractPose a = halt_;
    const double ds = p_.double_support_rad;
    const double phi_r = mu, phi_l = mu + std::numbers::pi;
    const double adv = p_.swing_stop_advance_rad;
    const double s_l = legSwing(phi_l - p_.sag_swing_phase_offset_rad, ds, adv);
    const double s_r = legSwing(phi_r - p_.sag_swing_phase_offset_rad, ds, adv);

    // Sagittal swing magnitude, forward and backward gradients joined smoothly at v_g.x = 0.
    const double e = std::max(p_.abs_smoothing, 1e-9);
    const double gx2 = g.x * g.x / std::sqrt(g.x * g.x + e * e);
    const double sag_mag = 0.5 * (p_.sag_swing_grad_fwd_rad + p_.sag_swing_grad_bwd_rad) * g.x +
                           0.5 * (p_.sag_swing_grad_fwd_rad - p_.sag_swing_grad_bwd_rad) * gx2;
    const double lat_mag = p_.lat_swing_grad_rad * g.y;
    const double rot_mag = p_.rot_swing_grad_rad * g.z;
    const double height =
        p_.step_height + p_.step_height_grad_x * sabs(g.x) + p_.step_height_grad_y * sabs(g.y);
    const double hip = (p_.hip_swing_rad + p_.hip_swing_grad_y_rad * sabs(g.y)) *
                       std::sin(mu - p_.hip_swing_phase_offset_rad);
    const auto& o = fb.offsets;

    // Leg-extension compensation of the lateral hip angle (CpgParams): hip height change over
    // reach.
    const double hip_sin = std::sin(b * o.hip_angle_x_rad);
    auto hipCompensation = [&](const model::LegKinematics& kin) {
        if (!p_.hip_angle_extension_compensation) return 0.0;
        return kin.geometry().hip_point_m.y() * hip_sin / kin.geometry().maxReach();
    };
    const double hip_ext_left = hipCompensation(*left_), hip_ext_right = hipCompensation(*right_);
    auto leg = [&](AbstractLegPose& l, double phi, double side, double swing, double fade,
                   double hip_extension) {
        const double lift = legLift(phi, ds, p_.lift_ramp_fraction);
        l.extension += b * height * lift;
        l.foot_angle_y += b * p_.foot_lift_trim_rad * lift;
        // The lift angle (the paper's "angle at which the feet are lifted"): the leg pitches by a
        // fixed ratio of its lift extension; the foot angle is trunk-relative and stays.
        l.angle_y += p_.lift_angle_ratio * b * height * lift;
        l.angle_y += -b * sag_mag * swing;
        // Lateral and rotational swing: the leg leading in the direction of motion opens
        // outwards, the trailing one closes back to the halt pose, so the feet never cross.
        l.angle_x += b * (lat_mag * swing + side * p_.lat_swing_grad_rad * sabs(g.y));
        l.angle_z += b * (rot_mag * swing + side * p_.rot_swing_grad_rad * sabs(g.z));
        l.angle_x += b * hip;
        // Leaning is a hip motion: leg and foot angles rotate together.
        l.angle_x -= lean_x;
        l.foot_angle_x -= lean_x;
        l.angle_y -= lean_y;
        l.foot_angle_y -= lean_y;
        // Feedback (feedback_actions.hpp): hip angle = leg and foot angles, foot angles.
        l.angle_x += b * o.hip_angle_x_rad;
        l.extension += hip_extension;
        l.foot_angle_x +=
            b * (o.hip_angle_x_rad + o.foot_angle_x_rad + fade * o.support_foot_angle_x_rad);
        l.angle_y += b * o.hip_angle_y_rad;
        l.foot_angle_y +=
            b * (o.hip_angle_y_rad + o.foot_angle_y_rad + fade * o.support_foot_angle_y_rad);
    };
    leg(a.left_leg, phi_l, 1.0, s_l, fb.support_fade_left, hip_ext_left);
    leg(a.right_leg, phi_r, -1.0, s_r, fb.support_fade_right, hip_ext_right);

    // Arm swing opposite to the contralateral leg: the left arm goes forward with the right leg.
    const double arm = p_.arm_swing_grad_rad * g.x;
    a.left_arm.angle_y += -b * arm * s_r + b * o.arm_angle_y_rad;
    a.right_arm.angle_y += -b * arm * s_l + b * o.arm_angle_y_rad;
    a.left_arm.angle_x += b * o.arm_angle_x_rad;
    a.right_arm.angle_x += b * o.arm_angle_x_rad;
    // eq. (10) on the final abstract pose, and no hyperextended knee (pose_limits.hpp).
    return limitPose(a, p_.limits);
}

const CpgOutput& Cpg::update(bool walk, const GaitCommand& target, double dt_s,
                             const CpgFeedbackInput& fb) {
    if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return out_;
    const bool want = walk;
    const GaitCommand zero{};
    const bool moving = state_ != CpgState::Standing;
    const GaitCommand& gcv = limiter_.update(want && moving ? target : zero, dt_s);

    const double a = dt_s / (p_.lean_acc_time_constant_s + dt_s);
    const GaitCommand rate = limiter_.rate();
    lean_rate_x_ += a * (rate.x - lean_rate_x_);
    lean_rate_y_ += a * (rate.y - lean_rate_y_);

    const double f = std::max(p_.frequency_steps_s + fb.frequency_delta_steps_s, 1e-6);
    double b = 0.0;
    switch (state_) {
        case CpgState::Standing:
            if (want) {
                state_ = CpgState::Starting;
                blend_progress_ = 0.0;
                // The leg leading in the direction of motion steps first: the left leg swings
                // first from mu = 0, the right leg from mu = pi. At blend 0 the pose does not
                // depend on mu, so this is continuous.
                const double e = p_.start_leg_deadband;
                const bool right_first =
                    target.y < -e || (std::fabs(target.y) <= e && target.z < -e);
                mu_ = right_first ? std::numbers::pi : 0.0;
            }
            break;
        default:
            break;
    }
    if (state_ != CpgState::Standing) {
        const double dmu = std::numbers::pi * f * dt_s;  // eq. (7)
        const double mu_prev = mu_;
        const bool crossed = std::floor((mu_prev + dmu) / std::numbers::pi) !=
                             std::floor(mu_prev / std::numbers::pi);
        mu_ = wrapPhase(mu_prev + dmu);
        blend_progress_ += dmu;
        if (state_ == CpgState::Starting) {
            b = smoothstep(blend_progress_ / p_.start_blend_phase_rad);
            if (blend_progress_ >= p_.start_blend_phase_rad) state_ = CpgState::Walking;
        } else if (state_ == CpgState::Walking) {
            b = 1.0;
            if (!want && crossed && gcv.norm() <= p_.stopping_gcv_norm) {
                state_ = CpgState::Stopping;  // at a step boundary: blend out over the next step
                blend_progress_ = mu_ >= 0.0 ? mu_ : mu_ + std::numbers::pi;
                blend_progress_ = std::fmod(blend_progress_, std::numbers::pi);
            }
        }
        if (state_ == CpgState::Stopping) {
            b = 1.0 - smoothstep(blend_progress_ / p_.stop_blend_phase_rad);
            if (blend_progress_ >= p_.stop_blend_phase_rad) {
                state_ = CpgState::Standing;
                b = 0.0;
                limiter_.reset();
                lean_rate_x_ = lean_rate_y_ = 0.0;
                // All offsets are zero at b = 0: snap to the nearest step boundary.
                mu_ = std::fabs(mu_) < 0.5 * std::numbers::pi ? 0.0 : std::numbers::pi;
            }
        }
    }

    const double ex = std::max(p_.abs_smoothing, 1e-9);
    const double gx2 = gcv.x * gcv.x / std::sqrt(gcv.x * gcv.x + ex * ex);
    // Forward v_g.x leans forward by lean_grad_fwd, backward v_g.x leans backward by lean_grad_bwd.
    const double lean_v = 0.5 * (p_.lean_grad_fwd_rad + p_.lean_grad_bwd_rad) * gcv.x +
                          0.5 * (p_.lean_grad_fwd_rad - p_.lean_grad_bwd_rad) * gx2;
    const double lean_y = b * (lean_v + p_.lean_acc_grad_x_rad_s * lean_rate_x_);
    const double lean_x = -b * p_.lean_acc_grad_y_rad_s * lean_rate_y_;

    const GaitCommand swing_gcv{gcv.x + fb.step_gcv_offset.x, gcv.y + fb.step_gcv_offset.y,
                                gcv.z + fb.step_gcv_offset.z};
    out_.abstract = abstractPose(mu_, swing_gcv, b, lean_x, lean_y, fb);
    out_.joint.left_arm = toJoint(out_.abstract.left_arm);
    out_.joint.right_arm = toJoint(out_.abstract.right_arm);
    auto inverse = [&](const AbstractLegPose& al, const model::LegKinematics& kin, double phi,
                       InverseLegPose& inv, JointLegPose& jl) {
        inv = toInverse(al, kin);
        // The inverse kinematic CoM shift, softly saturated as the angles are (eq. 10).
        inv.foot_pos.x() += b * limitComShift(fb.offsets.foot_pos_x_m, p_.limits);
        inv.foot_pos.y() += b * limitComShift(fb.offsets.foot_pos_y_m, p_.limits);
        if (fb.virtual_slope.height_gradient_m != 0.0) {
            const double swing = legSwing(phi - p_.sag_swing_phase_offset_rad,
                                          p_.double_support_rad, p_.swing_stop_advance_rad);
            inv.foot_pos.z() +=
                b * VirtualSlope::footHeightOffset(fb.virtual_slope, swing,
                                                   supportWeight(phi, p_.double_support_rad));
        }
        jl = toJoint(inv, kin);
    };
    inverse(out_.abstract.left_leg, *left_, mu_ + std::numbers::pi, out_.left_foot,
            out_.joint.left_leg);
    inverse(out_.abstract.right_leg, *right_, mu_, out_.right_foot, out_.joint.right_leg);

    const double w_r = supportWeight(mu_, p_.double_support_rad);
    out_.support_coeff_right = 0.5 + b * (w_r - 0.5);
    out_.support_coeff_left = 1.0 - out_.support_coeff_right;
    out_.support_foot =
        out_.support_coeff_right >= 0.5 ? common::Side::kRight : common::Side::kLeft;
    out_.phase_rad = mu_;
    out_.frequency_steps_s = f;
    out_.blend = b;
    out_.walking = state_ != CpgState::Standing;
    out_.gcv = gcv;
    out_.state = state_;
    out_.lean_pitch_rad = lean_y;
    return out_;
}

}  // namespace stride::gait
