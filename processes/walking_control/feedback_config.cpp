#include "feedback_config.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace stride::walking_control {

namespace {

double rd(const common::Config& c, const std::string& k, double v, double lo, double hi) {
    return c.getInRange(k, v, lo, hi);
}

}  // namespace

gait::FusedAngleFeedbackParams feedbackParams(const common::Config& f) {
    gait::FusedAngleFeedbackParams p;

    const auto lc = f.optionalSection("limit_cycle");  // §V-A expected fused angles
    auto& l = p.limit_cycle;
    l.roll_offset_rad = rd(lc, "roll_offset_rad", l.roll_offset_rad, -0.5, 0.5);
    l.roll_magnitude_rad = rd(lc, "roll_magnitude_rad", l.roll_magnitude_rad, 0.0, 0.5);
    l.roll_phase_rad = rd(lc, "roll_phase_rad", l.roll_phase_rad, -7.0, 7.0);
    l.pitch_offset_rad = rd(lc, "pitch_offset_rad", l.pitch_offset_rad, -0.5, 0.5);
    l.pitch_magnitude_rad = rd(lc, "pitch_magnitude_rad", l.pitch_magnitude_rad, 0.0, 0.5);
    l.pitch_phase_rad = rd(lc, "pitch_phase_rad", l.pitch_phase_rad, -7.0, 7.0);
    l.include_gait_lean = lc.get<bool>("include_gait_lean", l.include_gait_lean);

    const auto pc = f.optionalSection("proportional");  // eq. (11)
    auto& P = p.proportional;
    P.enabled = pc.get<bool>("enabled", P.enabled);
    P.mean_filter_s = rd(pc, "mean_filter_s", P.mean_filter_s, 0.0, 10.0);
    P.deadband_lat_rad = rd(pc, "deadband_lat_rad", P.deadband_lat_rad, 0.0, 1.0);
    P.deadband_sag_rad = rd(pc, "deadband_sag_rad", P.deadband_sag_rad, 0.0, 1.0);
    P.gain_lat = rd(pc, "gain_lat", P.gain_lat, -100.0, 100.0);
    P.gain_sag = rd(pc, "gain_sag", P.gain_sag, -100.0, 100.0);

    const auto dc = f.optionalSection("derivative");  // WLBF slope
    auto& D = p.derivative;
    D.enabled = dc.get<bool>("enabled", D.enabled);
    D.wlbf_window_s = rd(dc, "wlbf_window_s", D.wlbf_window_s, 0.0, 10.0);
    D.deadband_lat_rad_s = rd(dc, "deadband_lat_rad_s", D.deadband_lat_rad_s, 0.0, 10.0);
    D.deadband_sag_rad_s = rd(dc, "deadband_sag_rad_s", D.deadband_sag_rad_s, 0.0, 10.0);
    D.gain_lat = rd(dc, "gain_lat", D.gain_lat, -100.0, 100.0);
    D.gain_sag = rd(dc, "gain_sag", D.gain_sag, -100.0, 100.0);

    const auto ic = f.optionalSection("integral");  // eq. (12)-(14)
    auto& I = p.integral;
    I.enabled = ic.get<bool>("enabled", I.enabled);
    I.half_life_s = rd(ic, "half_life_s", I.half_life_s, 0.0, 1e6);
    I.mean_filter_s = rd(ic, "mean_filter_s", I.mean_filter_s, 0.0, 10.0);
    I.gain_lat = rd(ic, "gain_lat", I.gain_lat, -100.0, 100.0);
    I.gain_sag = rd(ic, "gain_sag", I.gain_sag, -100.0, 100.0);
    I.freeze_after_s = rd(ic, "freeze_after_s", I.freeze_after_s, 0.0, 60.0);
    I.decay_after_s = rd(ic, "decay_after_s", I.decay_after_s, 0.0, 1e6);

    const auto ac = f.optionalSection("actions");  // eq. (9)
    auto& A = p.actions;
    A.enabled = ac.get<bool>("enabled", A.enabled);
    if (ac.has("gains")) {
        const auto gc = ac.section("gains");
        A.gains.setZero();
        for (std::size_t a = 0; a < gait::kCorrectiveActions; ++a) {
            const std::string an(gait::name(static_cast<gait::CorrectiveAction>(a)));
            if (!gc.has(an)) continue;
            const auto row = gc.section(an);
            for (std::size_t t = 0; t < gait::kFeedbackTerms; ++t) {
                const std::string tn(gait::name(static_cast<gait::FeedbackTerm>(t)));
                A.gains(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(t)) =
                    rd(row, tn, 0.0, -1e3, 1e3);
            }
        }
    }
    for (const auto& d : ac.get<std::vector<std::string>>("disabled", {})) {
        bool found = false;
        for (std::size_t a = 0; a < gait::kCorrectiveActions; ++a) {
            if (gait::name(static_cast<gait::CorrectiveAction>(a)) == d) {
                A.action_enabled[a] = false;
                found = true;
            }
        }
        if (!found) ac.fail("disabled", "unknown corrective action '" + d + "'");
    }

    const auto sf = f.optionalSection("support_fade");
    p.support_fade.double_support_phase_rad =
        rd(sf, "double_support_phase_rad", p.support_fade.double_support_phase_rad, 0.0, 3.2);
    p.support_fade.fade_phase_rad =
        rd(sf, "fade_phase_rad", p.support_fade.fade_phase_rad, 0.0, 3.2);

    const auto tc = f.optionalSection("timing");  // eq. (15)-(17)
    auto& T = p.timing;
    T.enabled = tc.get<bool>("enabled", T.enabled);
    T.mean_filter_s = rd(tc, "mean_filter_s", T.mean_filter_s, 0.0, 10.0);
    T.weight_factor = rd(tc, "weight_factor", T.weight_factor, 1.0, 100.0);
    T.double_support_phase_rad =
        rd(tc, "double_support_phase_rad", T.double_support_phase_rad, 0.0, 3.2);
    T.deadband_rad = rd(tc, "deadband_rad", T.deadband_rad, 0.0, 1.0);
    T.gain_speed_up = rd(tc, "gain_speed_up", T.gain_speed_up, 0.0, 1000.0);
    T.gain_slow_down = rd(tc, "gain_slow_down", T.gain_slow_down, 0.0, 1000.0);
    T.min_frequency_steps_s = rd(tc, "min_frequency_steps_s", T.min_frequency_steps_s, 0.0, 10.0);
    T.max_frequency_steps_s = rd(tc, "max_frequency_steps_s", T.max_frequency_steps_s, 0.1, 10.0);

    const auto vc = f.optionalSection("virtual_slope");  // §V-E
    auto& V = p.virtual_slope;
    V.enabled = vc.get<bool>("enabled", V.enabled);
    V.min_angle_rad = rd(vc, "min_angle_rad", V.min_angle_rad, 0.0, 1.0);
    V.gain_ascending_m_per_rad =
        rd(vc, "gain_ascending_m_per_rad", V.gain_ascending_m_per_rad, -10.0, 10.0);
    V.gain_descending_m_per_rad =
        rd(vc, "gain_descending_m_per_rad", V.gain_descending_m_per_rad, -10.0, 10.0);
    V.swing_leg_only = vc.get<bool>("swing_leg_only", V.swing_leg_only);

    const auto ec = f.optionalSection("excitation");  // §VI tuning (tools/tune)
    auto& E = p.excitation;
    E.enabled = ec.get<bool>("enabled", E.enabled);
    const auto action = ec.get<std::string>("action", std::string(gait::name(E.action)));
    bool known = false;
    for (std::size_t a = 0; a < gait::kCorrectiveActions; ++a) {
        if (gait::name(static_cast<gait::CorrectiveAction>(a)) == action) {
            E.action = static_cast<gait::CorrectiveAction>(a);
            known = true;
        }
    }
    if (!known) ec.fail("action", "unknown corrective action '" + action + "'");
    E.start_after_s = rd(ec, "start_after_s", E.start_after_s, 0.0, 600.0);
    auto& S = E.signal;
    S.frequencies_hz = ec.get<std::vector<double>>("frequencies_hz", S.frequencies_hz);
    S.base_frequency_hz = rd(ec, "base_frequency_hz", S.base_frequency_hz, 1e-3, 100.0);
    S.min_frequency_hz = rd(ec, "min_frequency_hz", S.min_frequency_hz, 1e-3, 100.0);
    S.max_frequency_hz = rd(ec, "max_frequency_hz", S.max_frequency_hz, 1e-3, 100.0);
    S.count = static_cast<int>(rd(ec, "count", S.count, 1, 200));
    S.peak_amplitude = rd(ec, "peak_amplitude", S.peak_amplitude, 0.0, 1.0);
    S.offset = rd(ec, "offset", S.offset, -1.0, 1.0);
    S.ramp_in_s = rd(ec, "ramp_in_s", S.ramp_in_s, 0.0, 60.0);
    return p;
}

}  // namespace stride::walking_control
