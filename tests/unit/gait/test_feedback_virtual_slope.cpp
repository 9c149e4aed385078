#include <gtest/gtest.h>

#include "stride/gait/feedback_virtual_slope.hpp"

using namespace stride::gait;

TEST(VirtualSlope, ForwardTiltWalkingForwardLiftsTheFront) {
    VirtualSlope v;
    const auto o = v.update(0.1, 1.0);
    EXPECT_NEAR(o.height_gradient_m, 0.08 * (0.1 - 0.04), 1e-15);
    EXPECT_NEAR(v.footHeightOffset(1.0, 0.0), o.height_gradient_m, 1e-15);  // front
    EXPECT_DOUBLE_EQ(v.footHeightOffset(-1.0, 0.0), 0.0);                   // back
    EXPECT_NEAR(v.footHeightOffset(0.0, 0.0), 0.5 * o.height_gradient_m, 1e-15);
}

TEST(VirtualSlope, BackwardTiltLiftsTheBackWithTheDescendingGain) {
    VirtualSlopeParams p;
    p.gain_descending_m_per_rad = 0.02;
    VirtualSlope v(p);
    const auto o = v.update(-0.1, 0.5);
    EXPECT_NEAR(o.height_gradient_m, -0.02 * 0.06 * 0.5, 1e-15);
    EXPECT_DOUBLE_EQ(v.footHeightOffset(1.0, 0.0), 0.0);
    EXPECT_NEAR(v.footHeightOffset(-1.0, 0.0), 0.02 * 0.06 * 0.5, 1e-15);
    // Walking backwards while tilted backwards is "ascending": touchdown end (the rear) lifted.
    const auto b = v.update(-0.1, -0.5);
    EXPECT_NEAR(b.height_gradient_m, 0.08 * 0.06 * 0.5, 1e-15);
    EXPECT_GT(v.footHeightOffset(1.0, 0.0), 0.0);
}

TEST(VirtualSlope, DeadbandWalkInPlaceAndDisabled) {
    VirtualSlope v;
    EXPECT_EQ(v.update(0.039, 1.0).height_gradient_m, 0.0);
    EXPECT_EQ(v.update(0.3, 0.0).height_gradient_m, 0.0);
    VirtualSlopeParams p;
    p.enabled = false;
    VirtualSlope off(p);
    EXPECT_EQ(off.update(0.5, 1.0).height_gradient_m, 0.0);
    EXPECT_EQ(off.footHeightOffset(1.0, 0.0), 0.0);
    for (double s = -1.0; s <= 1.0; s += 0.1) {
        v.update(-0.3, 1.0);
        EXPECT_GE(v.footHeightOffset(s, 0.0), 0.0);
        v.update(0.3, 1.0);
        EXPECT_GE(v.footHeightOffset(s, 0.0), 0.0);
    }
}

TEST(VirtualSlope, SwingLegOnlyFadesTheLiftWithTheLegsShareOfSupport) {
    // swing_leg_only: the paper's offset times (1 - support weight): all of it in the swing, none
    // in single support, and a smooth hand-over in double support.
    VirtualSlopeParams both_p, swing_p;
    swing_p.swing_leg_only = true;
    VirtualSlope both(both_p), swing(swing_p);
    for (double dev : {0.2, -0.2}) {
        both.update(dev, 1.0);
        EXPECT_TRUE(swing.update(dev, 1.0).swing_leg_only);
        EXPECT_EQ(swing.output().height_gradient_m, both.output().height_gradient_m);
        for (double s = -1.0; s <= 1.0; s += 0.25)
            for (double w : {0.0, 0.3, 1.0}) {
                EXPECT_NEAR(swing.footHeightOffset(s, w), (1.0 - w) * both.footHeightOffset(s, w),
                            1e-15)
                    << "dev " << dev << " swing " << s << " weight " << w;
                EXPECT_EQ(both.footHeightOffset(s, w), both.footHeightOffset(s, 0.0));
            }
        EXPECT_EQ(swing.footHeightOffset(0.0, 1.0), 0.0);  // single support: level
    }
}
