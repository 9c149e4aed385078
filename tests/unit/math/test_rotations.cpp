// Quaternion / rotation matrix / ZYX Euler conversions and wrapAngle.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "rotation_samples.hpp"
#include "stride/math/rotations.hpp"

namespace sm = stride::math;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

using stride::testing::quatDiff;
using stride::testing::randomQuat;

constexpr int kSamples = 100000;

}  // namespace

TEST(WrapAngle, KnownValues) {
    EXPECT_DOUBLE_EQ(sm::wrapAngle(0.0), 0.0);
    EXPECT_DOUBLE_EQ(sm::wrapAngle(std::numbers::pi), std::numbers::pi);
    EXPECT_DOUBLE_EQ(sm::wrapAngle(-std::numbers::pi), std::numbers::pi);  // range is (-pi, pi]
    EXPECT_NEAR(sm::wrapAngle(3.0 * std::numbers::pi), std::numbers::pi, 1e-15);
    EXPECT_NEAR(sm::wrapAngle(-3.0 * std::numbers::pi), std::numbers::pi, 1e-15);
    EXPECT_NEAR(sm::wrapAngle(2.0 * std::numbers::pi), 0.0, 1e-15);
    EXPECT_NEAR(sm::wrapAngle(1.0 + 2.0 * std::numbers::pi), 1.0, 1e-15);
    EXPECT_NEAR(sm::wrapAngle(-1.0 - 4.0 * std::numbers::pi), -1.0, 1e-14);
    EXPECT_DOUBLE_EQ(sm::wrapAngle(1e-300), 1e-300);
    EXPECT_TRUE(std::isnan(sm::wrapAngle(std::nan(""))));
}

TEST(WrapAngle, RangeAndEquivalence) {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1000.0, 1000.0);
    for (int i = 0; i < kSamples; ++i) {
        const double a = u(rng);
        const double w = sm::wrapAngle(a);
        ASSERT_GT(w, -std::numbers::pi);
        ASSERT_LE(w, std::numbers::pi);
        ASSERT_NEAR(std::sin(w), std::sin(a), 1e-12);
        ASSERT_NEAR(std::cos(w), std::cos(a), 1e-12);
    }
}

TEST(Rotations, QuatRotmatRoundTrip) {
    std::mt19937_64 rng(2);
    for (int i = 0; i < kSamples; ++i) {
        const Quaterniond q = randomQuat(rng);
        const Matrix3d R = sm::rotmatFromQuat(q);
        const Quaterniond q2 = sm::quatFromRotmat(R);
        ASSERT_GE(q2.w(), 0.0);
        ASSERT_LT(quatDiff(q, q2), 1e-12) << i;
    }
}

TEST(Rotations, EulerMatchesElementaryRotations) {
    const sm::EulerZYX e{0.7, -0.4, 1.9};
    const Quaterniond expected = Eigen::AngleAxisd(e.yaw, Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(e.pitch, Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(e.roll, Vector3d::UnitX());
    EXPECT_LT(quatDiff(sm::quatFromEuler(e), expected), 1e-15);
    EXPECT_LT((sm::rotmatFromEuler(e) - expected.toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT(
        quatDiff(sm::quatFromYaw(0.7), Quaterniond(Eigen::AngleAxisd(0.7, Vector3d::UnitZ()))),
        1e-16);
}

TEST(Rotations, RotationToEulerToRotationIsExact) {
    std::mt19937_64 rng(3);
    for (int i = 0; i < kSamples; ++i) {
        const Quaterniond q = randomQuat(rng);
        const sm::EulerZYX e = sm::eulerFromQuat(q);
        ASSERT_GT(e.yaw, -std::numbers::pi);
        ASSERT_LE(e.yaw, std::numbers::pi);
        ASSERT_GE(e.pitch, -std::numbers::pi / 2);
        ASSERT_LE(e.pitch, std::numbers::pi / 2);
        ASSERT_GT(e.roll, -std::numbers::pi);
        ASSERT_LE(e.roll, std::numbers::pi);
        ASSERT_LT(quatDiff(sm::quatFromEuler(e), q), 1e-12) << i;
        const Matrix3d R = q.toRotationMatrix();
        ASSERT_LT((sm::rotmatFromEuler(sm::eulerFromRotmat(R)) - R).cwiseAbs().maxCoeff(), 1e-12);
    }
}

TEST(Rotations, EulerToRotationToEulerAwayFromGimbalLock) {
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> uy(-std::numbers::pi, std::numbers::pi),
        up(-std::numbers::pi / 2 + 1e-3, std::numbers::pi / 2 - 1e-3);
    for (int i = 0; i < kSamples; ++i) {
        const sm::EulerZYX e{uy(rng), up(rng), uy(rng)};
        const sm::EulerZYX e2 = sm::eulerFromRotmat(sm::rotmatFromEuler(e));
        ASSERT_NEAR(sm::wrapAngle(e2.yaw - e.yaw), 0.0, 1e-9);
        ASSERT_NEAR(e2.pitch, e.pitch, 1e-9);
        ASSERT_NEAR(sm::wrapAngle(e2.roll - e.roll), 0.0, 1e-9);
    }
}

TEST(Rotations, EulerGimbalLockAndNearIt) {
    for (double pitch : {std::numbers::pi / 2, -std::numbers::pi / 2, std::numbers::pi / 2 - 1e-12,
                         -std::numbers::pi / 2 + 1e-9, std::numbers::pi / 2 - 1e-6}) {
        for (double yaw : {0.0, 0.3, -2.5, std::numbers::pi}) {
            for (double roll : {0.0, 1.1, -0.4}) {
                const sm::EulerZYX e{yaw, pitch, roll};
                const Quaterniond q = sm::quatFromEuler(e);
                const sm::EulerZYX e2 = sm::eulerFromQuat(q);
                EXPECT_NEAR(e2.pitch, pitch, 1e-12) << yaw << " " << roll;
                EXPECT_LT(quatDiff(sm::quatFromEuler(e2), q), 1e-12) << yaw << " " << roll;
            }
        }
    }
    // Exact lock: roll is reported as 0 and yaw carries yaw - roll (pitch +pi/2).
    const sm::EulerZYX e2 =
        sm::eulerFromRotmat(sm::rotmatFromEuler({0.5, std::numbers::pi / 2, 0.2}));
    const Matrix3d R = sm::rotmatFromEuler({0.5, std::numbers::pi / 2, 0.2});
    EXPECT_LT((sm::rotmatFromEuler(e2) - R).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Rotations, PureYawAndIdentity) {
    const sm::EulerZYX id = sm::eulerFromQuat(Quaterniond::Identity());
    EXPECT_EQ(id.yaw, 0.0);
    EXPECT_EQ(id.pitch, 0.0);
    EXPECT_EQ(id.roll, 0.0);
    for (double yaw : {0.1, -1.0, 3.0, std::numbers::pi, -std::numbers::pi + 1e-9}) {
        const sm::EulerZYX e = sm::eulerFromQuat(sm::quatFromYaw(yaw));
        EXPECT_NEAR(sm::wrapAngle(e.yaw - yaw), 0.0, 1e-15);
        EXPECT_NEAR(e.pitch, 0.0, 1e-15);
        EXPECT_NEAR(e.roll, 0.0, 1e-15);
    }
}

TEST(Rotations, RotationAngleBetween) {
    const Quaterniond a = sm::quatFromEuler({0.3, 0.2, -0.1});
    for (double ang : {0.0, 1e-12, 1e-6, 0.5, 3.0, std::numbers::pi}) {
        const Quaterniond b =
            a * Quaterniond(Eigen::AngleAxisd(ang, Vector3d(1, 2, 3).normalized()));
        EXPECT_NEAR(sm::rotationAngleBetween(a, b), ang, 1e-15 + 1e-14 * ang);
        Quaterniond nb = b;
        nb.coeffs() *= -1.0;
        EXPECT_NEAR(sm::rotationAngleBetween(a, nb), ang, 1e-15 + 1e-14 * ang);
    }
}
