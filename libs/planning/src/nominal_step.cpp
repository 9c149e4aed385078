#include "stride/planning/nominal_step.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace stride::planning {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kZeroVelocity = 1e-9;  // m/s: below this a velocity component counts as zero

// Interval of T > 0 with v T ∈ [lo, hi] (eq. 7 for one velocity component).
void durationInterval(double v, double lo, double hi, double& t_lo, double& t_hi) {
    if (std::abs(v) < kZeroVelocity) {
        t_lo = -kInf;
        t_hi = kInf;
    } else if (v > 0) {
        t_lo = lo / v;
        t_hi = hi / v;
    } else {
        t_lo = hi / v;
        t_hi = lo / v;
    }
}

}  // namespace

NominalStep computeNominalStep(const NominalStepParams& params, double omega,
                               const Eigen::Vector2d& velocity_m_s, common::Side stance,
                               double yaw_rate_rad_s) {
    const StepLimits& lim = params.limits;
    const double vx = velocity_m_s.x();
    const double vy = velocity_m_s.y();
    const double lp = params.pelvis_width_m;

    // eq. (7): B¹ from the step length, B² from the lateral motion, B³ the duration bounds.
    double b1_lo = 0, b1_hi = 0, b2_lo = 0, b2_hi = 0;
    durationInterval(vx, lim.step_length_min_m, lim.step_length_max_m, b1_lo, b1_hi);
    double drift_lo = 0.0, drift_hi = 0.0;  // allowed per-step lateral drift W = v_y T
    if (params.lateral_timing_bound == LateralTimingBound::kPaperEq7) {
        drift_lo = lim.step_width_min_m;
        drift_hi = lim.step_width_max_m;
        if (vy < 0) {
            drift_lo = -lim.step_width_max_m;
            drift_hi = -lim.step_width_min_m;
        }
    } else {
        const double d =
            std::max(0.0, std::min(lim.step_width_max_m - lp, lp - lim.step_width_min_m));
        drift_lo = -d;
        drift_hi = d;
    }
    durationInterval(vy, drift_lo, drift_hi, b2_lo, b2_hi);

    NominalStep out;
    // eq. (8)
    out.duration_lower_bound_s = std::max({b1_lo, b2_lo, lim.step_duration_min_s});
    out.duration_upper_bound_s = std::min({b1_hi, b2_hi, lim.step_duration_max_s});
    out.velocity_feasible = out.duration_lower_bound_s <= out.duration_upper_bound_s;
    // eq. (9): the middle of the span keeps the values far from their bounds.
    double t_nom = 0.5 * (out.duration_lower_bound_s + out.duration_upper_bound_s);
    t_nom = std::clamp(t_nom, lim.step_duration_min_s, lim.step_duration_max_s);
    out.duration_s = t_nom;
    out.length_m = std::clamp(vx * t_nom, lim.step_length_min_m, lim.step_length_max_m);
    out.width_m =
        std::clamp(vy * t_nom, std::min(drift_lo, drift_hi), std::max(drift_lo, drift_hi));
    if (std::abs(vy) < kZeroVelocity) out.width_m = 0.0;
    out.tau = std::exp(omega * t_nom);

    // Left stance: the right foot lands at −l_p (+ drift); right stance: at +l_p.
    const double side = (stance == common::Side::kLeft) ? -1.0 : 1.0;
    out.landing_m = Eigen::Vector2d(out.length_m, side * lp + out.width_m);
    // eq. (10), with (−1)^n = +1 for left stance: the DCM ends l_p/(1+τ) inside the new foot.
    out.dcm_offset_m.x() = out.length_m / (out.tau - 1.0);
    out.dcm_offset_m.y() = -side * lp / (1.0 + out.tau) - out.width_m / (1.0 - out.tau);

    const double psi = yaw_rate_rad_s * t_nom;
    out.yaw_change_rad = psi;
    if (psi != 0.0) {
        // ∫₀ᵀ R(ω_z t) dt v = T M(ψ) v with M = [[s, −(1−c)], [1−c, s]] / ψ (→ identity as ψ → 0;
        // the series for small ψ avoids the cancellation).
        const double a = std::abs(psi) < 1e-4 ? 1.0 - psi * psi / 6.0 : std::sin(psi) / psi;
        const double b =
            std::abs(psi) < 1e-4 ? psi / 2.0 - psi * psi * psi / 24.0 : (1.0 - std::cos(psi)) / psi;
        const Eigen::Vector2d step(out.length_m, out.width_m);  // v T, as saturated above
        const Eigen::Vector2d d(a * step.x() - b * step.y(), b * step.x() + a * step.y());
        const Eigen::Matrix2d rot = Eigen::Rotation2Dd(psi).toRotationMatrix();
        const Eigen::Vector2d c0(0.0, 0.5 * side * lp);
        const Eigen::Vector2d u = c0 + d + rot * c0;
        const double y_lo = side < 0 ? -lim.step_width_max_m : lim.step_width_min_m;
        const double y_hi = side < 0 ? -lim.step_width_min_m : lim.step_width_max_m;
        out.landing_m =
            Eigen::Vector2d(std::clamp(u.x(), lim.step_length_min_m, lim.step_length_max_m),
                            std::clamp(u.y(), y_lo, y_hi));
        out.dcm_offset_m = rot * out.dcm_offset_m;
    }
    return out;
}

}  // namespace stride::planning
