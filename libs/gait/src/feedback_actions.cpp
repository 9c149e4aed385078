#include "stride/gait/feedback_actions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stride::gait {

Eigen::Matrix<double, 6, 1> FusedFeedbackVector::vector() const {
    Eigen::Matrix<double, 6, 1> e;
    e << p.lat, p.sag, i.lat, i.sag, d.lat, d.sag;  // eq. (8) order
    return e;
}

std::string_view name(CorrectiveAction a) {
    static constexpr std::array<std::string_view, kCorrectiveActions> names = {
        "arm_angle_lat",          "arm_angle_sag",          "hip_angle_lat",
        "hip_angle_sag",          "foot_angle_cts_lat",     "foot_angle_cts_sag",
        "support_foot_angle_lat", "support_foot_angle_sag", "com_shift_lat",
        "com_shift_sag"};
    return names[static_cast<std::size_t>(a)];
}

std::string_view name(FeedbackTerm t) {
    static constexpr std::array<std::string_view, kFeedbackTerms> names = {
        "p_lat", "p_sag", "i_lat", "i_sag", "d_lat", "d_sag"};
    return names[static_cast<std::size_t>(t)];
}

CorrectiveGainMatrix defaultCorrectiveGains() {
    CorrectiveGainMatrix K = CorrectiveGainMatrix::Zero();
    auto set = [&K](CorrectiveAction a, FeedbackTerm t, double g) {
        K(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(t)) = g;
    };
    set(CorrectiveAction::ArmAngleSag, FeedbackTerm::PSag, 2.1);
    set(CorrectiveAction::ArmAngleSag, FeedbackTerm::DSag, 2.4);
    set(CorrectiveAction::ComShiftLat, FeedbackTerm::ILat, 0.05);
    set(CorrectiveAction::ComShiftSag, FeedbackTerm::ISag, 0.05);
    return K;
}

CorrectiveActions CorrectiveActionMixer::compute(const FusedFeedbackVector& e) const {
    CorrectiveActions out;
    if (!p_.enabled) return out;
    const Eigen::Matrix<double, 10, 1> u = p_.gains * e.vector();  // eq. (9)
    for (std::size_t k = 0; k < kCorrectiveActions; ++k)
        out.u[k] = p_.action_enabled[k] ? u(static_cast<Eigen::Index>(k)) : 0.0;
    return out;
}

CorrectivePoseOffsets toPoseOffsets(const CorrectiveActions& u) {
    using A = CorrectiveAction;
    CorrectivePoseOffsets o;
    // Rotations about +x/+y that tilt the robot towards negative roll/pitch have positive sign in
    // the project frame for every angle action (see the header), so they map 1:1.
    o.arm_angle_x_rad = u[A::ArmAngleLat];
    o.arm_angle_y_rad = u[A::ArmAngleSag];
    o.hip_angle_x_rad = u[A::HipAngleLat];
    o.hip_angle_y_rad = u[A::HipAngleSag];
    o.foot_angle_x_rad = u[A::FootAngleCtsLat];
    o.foot_angle_y_rad = u[A::FootAngleCtsSag];
    o.support_foot_angle_x_rad = u[A::SupportFootAngleLat];
    o.support_foot_angle_y_rad = u[A::SupportFootAngleSag];
    // CoM backwards relative to the feet = feet forwards; CoM left = feet to the right.
    o.foot_pos_x_m = u[A::ComShiftSag];
    o.foot_pos_y_m = -u[A::ComShiftLat];
    return o;
}

double supportFootFade(Leg leg, double mu, const SupportFootFadeParams& p) {
    constexpr double pi = std::numbers::pi;
    // Phase since this leg's touchdown, in [0, 2 pi): right touches down at 0, left at pi.
    double s = mu - (leg == Leg::Right ? 0.0 : pi);
    s = std::fmod(s, 2.0 * pi);
    if (s < 0.0) s += 2.0 * pi;
    const double start = std::clamp(p.double_support_phase_rad, 0.0, pi);
    const double end = pi;  // the other leg touches down
    const double len = end - start;
    if (len <= 0.0) return 0.0;
    const double fade = std::clamp(p.fade_phase_rad, 0.0, 0.5 * len);
    if (s < start || s > end) return 0.0;
    if (fade <= 0.0) return 1.0;
    return std::min({1.0, (s - start) / fade, (end - s) / fade});
}

}  // namespace stride::gait
