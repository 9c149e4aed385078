// ReferenceGait: h^d(θ) and its θ derivatives (eq. 9), the mirror step, the text format.
#include <gtest/gtest.h>

#include <sstream>

#include "test_helpers.hpp"

namespace stride::hzd {
namespace {

using test::fixtureRoles;

TEST(ReferenceGait, ThetaDerivativesMatchDifferences) {
    const ReferenceGait ref = test::syntheticReference();
    const Eigen::MatrixXd& E = fixtureRoles().legExchange();
    const StanceRoles& r = fixtureRoles().roles(stride::common::Side::kLeft);
    for (double th : {ref.thetaStart() + 0.01, 0.0, ref.thetaEnd() - 0.01}) {
        ReferenceSample s, sp, sm;
        ref.atTheta(th, stride::common::Side::kLeft, E, s);
        EXPECT_NEAR(r.theta_coeff.dot(s.h), th, 1e-12);  // θ(h(θ)) = θ
        const double h = 1e-5;
        ref.atTheta(th + h, stride::common::Side::kLeft, E, sp);
        ref.atTheta(th - h, stride::common::Side::kLeft, E, sm);
        EXPECT_NEAR(((sp.h - sm.h) / (2 * h) - s.dh).norm(), 0.0, 1e-7);
        EXPECT_NEAR(((sp.dh - sm.dh) / (2 * h) - s.ddh).norm(), 0.0, 1e-5);
        // The right-stance step is the mirror image.
        ReferenceSample rs;
        ref.atTheta(th, stride::common::Side::kRight, E, rs);
        EXPECT_NEAR((rs.h - E * s.h).norm(), 0.0, 1e-14);
        EXPECT_DOUBLE_EQ(rs.zmp.y(), -s.zmp.y());
        EXPECT_NEAR(fixtureRoles().theta(stride::common::Side::kRight, rs.h), th, 1e-12);
        // θ̇ of the nominal motion: θ_s / T.
        TimeSample ts;
        ref.atPhase(s.s, ts);
        EXPECT_NEAR(s.theta_rate_nom, r.theta_coeff.dot(ts.qd), 1e-12);
    }
}

TEST(ReferenceGait, TextRoundTripAndMalformedInput) {
    const ReferenceGait ref = test::syntheticReference();
    std::stringstream ss;
    ref.writeText(ss, "test\nsecond line");
    const ReferenceGait back = ReferenceGait::readText(ss, "roundtrip");
    EXPECT_EQ((back.alpha() - ref.alpha()).norm(), 0.0);
    EXPECT_EQ(back.duration(), ref.duration());
    EXPECT_EQ(back.jointNames(), ref.jointNames());
    EXPECT_EQ((back.zmpTable() - ref.zmpTable()).norm(), 0.0);
    for (const char* bad : {"dofs 14\ndegree 5\nduration_s 0.5\nzmp_samples 2\n",  // no joints
                            "dofs x\n", "degree 1\n", "duration_s -1\n", "foo 1\n",
                            "degree 2\njoint a 1 0 nan 0\n"}) {
        std::istringstream in(bad);
        EXPECT_THROW(ReferenceGait::readText(in, "bad"), std::runtime_error) << bad;
    }
}

}  // namespace
}  // namespace stride::hzd
