#include <gtest/gtest.h>

#include "stride/planning/lipm.hpp"

namespace sp = stride::planning;

TEST(Lipm, OmegaFromTableOneHeight) {
    sp::LipmParams p;
    EXPECT_NEAR(p.omega(), std::sqrt(9.81 / 0.8), 1e-15);
}

TEST(Lipm, ExactIntegrationMatchesDcmSolutionAndFineEuler) {
    const double w = sp::LipmParams{}.omega();
    sp::LipmState s;
    s.com_m = {0.1, -0.05};
    s.com_velocity_m_s = {0.7, 0.2};
    const Eigen::Vector2d cop(0.02, 0.1);
    const sp::LipmState e = sp::integrateLipm(s, cop, w, 0.3);
    // eq. (3): the DCM follows ξ(t) = (ξ0 − u0) e^{ωt} + u0.
    const Eigen::Vector2d xi = sp::dcmAfter(sp::dcm(s, w), cop, w, 0.3);
    EXPECT_LT((sp::dcm(e, w) - xi).norm(), 1e-12);
    // Against a fine semi-implicit integration of eq. (1) with a push.
    const Eigen::Vector2d a(1.5, -3.0);
    sp::LipmState f = s;
    const int n = 300000;
    for (int i = 0; i < n; ++i) {
        f.com_velocity_m_s += (w * w * (f.com_m - cop) + a) * (0.3 / n);
        f.com_m += f.com_velocity_m_s * (0.3 / n);
    }
    const sp::LipmState ep = sp::integrateLipm(s, cop, w, 0.3, a);
    EXPECT_LT((ep.com_m - f.com_m).norm(), 1e-5);
    EXPECT_LT((ep.com_velocity_m_s - f.com_velocity_m_s).norm(), 1e-4);
}
