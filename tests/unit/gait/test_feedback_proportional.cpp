#include <gtest/gtest.h>

#include "stride/gait/feedback_actions.hpp"
#include "stride/gait/feedback_proportional.hpp"
#include "stride/math/smooth.hpp"

using namespace stride::gait;

TEST(ProportionalFeedback, MeanFilterDeadbandGain) {
    ProportionalFeedbackParams p;
    p.mean_filter_s = 0.02;  // 4 samples at 200 Hz
    p.deadband_lat_rad = 0.01;
    p.deadband_sag_rad = 0.03;
    p.gain_lat = 2.0;
    p.gain_sag = 0.5;
    ProportionalFeedback f(p, 0.005);
    const double xs[] = {0.1, 0.02, 0.04, 0.06, 0.08};
    AxisPair out;
    for (double x : xs) out = f.update({-x, x});
    const double mean = (0.02 + 0.04 + 0.06 + 0.08) / 4.0;  // last 4
    EXPECT_NEAR(f.filtered().sag, mean, 1e-15);
    EXPECT_NEAR(out.sag, 0.5 * stride::math::smoothDeadband(mean, 0.03), 1e-15);
    EXPECT_NEAR(out.lat, 2.0 * stride::math::smoothDeadband(-mean, 0.01), 1e-15);
}

TEST(ProportionalFeedback, DeadbandSuppressesSmallDeviations) {
    ProportionalFeedback f({}, 0.005);
    AxisPair out;
    for (int k = 0; k < 40; ++k) out = f.update({0.005, 0.01});
    // Inside the smooth deadband only the quadratic remainder x^2 / (4 r) is left.
    EXPECT_NEAR(out.sag, 0.01 * 0.01 / (4 * 0.035), 1e-12);
    EXPECT_LT(out.sag, 0.001);
}

TEST(ProportionalFeedback, ForwardLeanGivesArmsBackward) {
    // Documented sign: theta > 0 (forward lean) -> e_Py > 0 -> arm angle sagittal activation > 0
    // -> abstract arm angle y > 0 (arms swing backwards, reaction tilts the trunk back).
    ProportionalFeedback f({}, 0.005);
    AxisPair e;
    for (int k = 0; k < 40; ++k) e = f.update({0.0, 0.1});
    EXPECT_GT(e.sag, 0.0);
    EXPECT_DOUBLE_EQ(e.lat, 0.0);
    FusedFeedbackVector v;
    v.p = e;
    const CorrectivePoseOffsets o = toPoseOffsets(CorrectiveActionMixer().compute(v));
    EXPECT_GT(o.arm_angle_y_rad, 0.0);
    EXPECT_NEAR(o.arm_angle_y_rad, 2.1 * e.sag, 1e-15);
}

TEST(ProportionalFeedback, DisabledIsExactlyZero) {
    ProportionalFeedbackParams p;
    p.enabled = false;
    ProportionalFeedback f(p, 0.005);
    for (int k = 0; k < 50; ++k) {
        const AxisPair out = f.update({0.3, -0.4});
        EXPECT_EQ(out.lat, 0.0);
        EXPECT_EQ(out.sag, 0.0);
    }
}

TEST(ProportionalFeedback, FilterLengthIsInSeconds) {
    // A step reaches its full filtered value after mean_filter_s at any control rate.
    for (double dt : {0.01, 0.005, 0.0025}) {
        ProportionalFeedbackParams p;
        p.deadband_sag_rad = 0.0;
        ProportionalFeedback f(p, dt);
        for (int k = 0; k < 200; ++k) f.update({0.0, 0.0});
        const int n = static_cast<int>(std::lround(0.05 / dt));
        AxisPair out;
        for (int k = 0; k < n; ++k) out = f.update({0.0, 1.0});
        EXPECT_NEAR(out.sag, 0.5, 1e-12) << "dt " << dt;  // half way after half the window
    }
}
