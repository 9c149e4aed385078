// Fused angles and tilt angles (Allgeuer & Behnke): definitions, round trips over dense random
// sets, quaternion path vs rotation matrix path, and the singular / boundary cases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "rotation_samples.hpp"
#include "stride/math/fused_angles.hpp"
#include "stride/math/rotations.hpp"

namespace sm = stride::math;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

using stride::testing::quatDiff;
using stride::testing::randomQuat;

constexpr int kSamples = 100000;

double matDiff(const Matrix3d& a, const Matrix3d& b) {
    return (a - b).cwiseAbs().maxCoeff();
}

double angleDiff(double a, double b) {
    return std::fabs(sm::wrapAngle(a - b));
}

// |(w, z)| = cos(alpha / 2): fused yaw is only meaningful (and comparable) away from alpha = pi.
double yawConditioning(const Quaterniond& q) {
    return std::hypot(q.w(), q.z());
}

}  // namespace

// --- Definitions ---------------------------------------------------------------------------------

TEST(FusedAngles, Identity) {
    const sm::FusedAngles f = sm::fusedFromQuat(Quaterniond::Identity());
    EXPECT_EQ(f.fused_yaw, 0.0);
    EXPECT_EQ(f.fused_pitch, 0.0);
    EXPECT_EQ(f.fused_roll, 0.0);
    EXPECT_TRUE(f.hemi);
    const sm::TiltAngles t = sm::tiltFromQuat(Quaterniond::Identity());
    EXPECT_EQ(t.fused_yaw, 0.0);
    EXPECT_EQ(t.tilt_axis_angle, 0.0);
    EXPECT_EQ(t.tilt_angle, 0.0);
    EXPECT_LT(quatDiff(sm::quatFromFused({}), Quaterniond::Identity()), 1e-16);
    EXPECT_LT(quatDiff(sm::quatFromTilt(sm::TiltAngles{}), Quaterniond::Identity()), 1e-16);
    const sm::FusedAngles fr = sm::fusedFromRotmat(Matrix3d::Identity());
    EXPECT_EQ(fr.fused_yaw, 0.0);
    EXPECT_EQ(fr.fused_pitch, 0.0);
    EXPECT_EQ(fr.fused_roll, 0.0);
    EXPECT_TRUE(fr.hemi);
}

TEST(FusedAngles, PureYaw) {
    for (double yaw : {0.2, -0.9, 2.8, std::numbers::pi, -std::numbers::pi + 1e-12, 1e-14}) {
        const Quaterniond q = sm::quatFromYaw(yaw);
        const sm::FusedAngles f = sm::fusedFromQuat(q);
        EXPECT_LT(angleDiff(f.fused_yaw, yaw), 1e-15) << yaw;
        EXPECT_EQ(f.fused_pitch, 0.0);
        EXPECT_EQ(f.fused_roll, 0.0);
        EXPECT_TRUE(f.hemi);
        const sm::FusedAngles fr = sm::fusedFromRotmat(q.toRotationMatrix());
        EXPECT_LT(angleDiff(fr.fused_yaw, yaw), 1e-15) << yaw;
        EXPECT_LT(quatDiff(sm::quatFromFused(f), q), 1e-16);
        EXPECT_NEAR(sm::tiltFromQuat(q).tilt_angle, 0.0, 1e-16);
    }
}

TEST(FusedAngles, PurePitchAndRollIncludingPlusMinus90) {
    for (double a : {0.3, -1.2, std::numbers::pi / 2, -std::numbers::pi / 2,
                     std::numbers::pi / 2 - 1e-9, -std::numbers::pi / 2 + 1e-12, 1e-13}) {
        const Quaterniond qp(AngleAxisd(a, Vector3d::UnitY()));
        const sm::FusedAngles fp = sm::fusedFromQuat(qp);
        EXPECT_NEAR(fp.fused_pitch, a, 1e-15) << a;
        EXPECT_NEAR(fp.fused_roll, 0.0, 1e-16);
        EXPECT_NEAR(fp.fused_yaw, 0.0, 1e-16);
        EXPECT_TRUE(fp.hemi);
        EXPECT_NEAR(sm::fusedFromRotmat(qp.toRotationMatrix()).fused_pitch, a, 1e-15);
        EXPECT_LT(quatDiff(sm::quatFromFused(fp), qp), 1e-15) << a;

        const Quaterniond qr(AngleAxisd(a, Vector3d::UnitX()));
        const sm::FusedAngles fr = sm::fusedFromQuat(qr);
        EXPECT_NEAR(fr.fused_roll, a, 1e-15) << a;
        EXPECT_NEAR(fr.fused_pitch, 0.0, 1e-16);
        EXPECT_NEAR(fr.fused_yaw, 0.0, 1e-16);
        EXPECT_NEAR(sm::fusedFromRotmat(qr.toRotationMatrix()).fused_roll, a, 1e-15);
        EXPECT_LT(quatDiff(sm::quatFromFused(fr), qr), 1e-15) << a;
    }
    // Beyond 90 degrees the body z axis points down: pitch folds back, hemi flips.
    const sm::FusedAngles f = sm::fusedFromQuat(Quaterniond(AngleAxisd(2.0, Vector3d::UnitY())));
    EXPECT_NEAR(f.fused_pitch, std::numbers::pi - 2.0, 1e-15);
    EXPECT_FALSE(f.hemi);
    EXPECT_LT(quatDiff(sm::quatFromFused(f), Quaterniond(AngleAxisd(2.0, Vector3d::UnitY()))),
              1e-15);
}

TEST(FusedAngles, DefinitionAgainstBodyAxes) {
    // sin(pitch) = -(body x axis).z, sin(roll) = (body y axis).z, hemi = (body z axis).z >= 0,
    // fused yaw = yaw of the tilt-free part, tilt angle = angle between body z and world z.
    std::mt19937_64 rng(11);
    for (int i = 0; i < kSamples; ++i) {
        const Quaterniond q = randomQuat(rng);
        const Matrix3d R = q.toRotationMatrix();
        const sm::FusedAngles f = sm::fusedFromQuat(q);
        ASSERT_NEAR(std::sin(f.fused_pitch), -R(2, 0), 4e-15);
        ASSERT_NEAR(std::sin(f.fused_roll), R(2, 1), 4e-15);
        ASSERT_EQ(f.hemi, R(2, 2) >= 0.0) << R(2, 2);
        const sm::TiltAngles t = sm::tiltFromQuat(q);
        ASSERT_NEAR(std::cos(t.tilt_angle), R(2, 2), 4e-15);
        if (yawConditioning(q) > 1e-6) {
            const Quaterniond qt = sm::quatFromYaw(-f.fused_yaw) * q;
            ASSERT_NEAR(qt.z(), 0.0, 1e-15);  // what is left is a pure tilt
        }
    }
}

// --- Round trips -------------------------------------------------------------------------------

TEST(FusedAngles, QuatFusedQuatRoundTrip) {
    std::mt19937_64 rng(12);
    double worst = 0.0;
    for (int i = 0; i < kSamples; ++i) {
        const Quaterniond q = randomQuat(rng);
        const sm::FusedAngles f = sm::fusedFromQuat(q);
        ASSERT_GT(f.fused_yaw, -std::numbers::pi);
        ASSERT_LE(f.fused_yaw, std::numbers::pi);
        ASSERT_LE(std::fabs(f.fused_pitch), std::numbers::pi / 2);
        ASSERT_LE(std::fabs(f.fused_roll), std::numbers::pi / 2);
        const double d = quatDiff(sm::quatFromFused(f), q);
        worst = std::max(worst, d);
        ASSERT_LT(d, 1e-9) << i;
    }
    std::printf("quat -> fused -> quat: worst %.3g over %d random orientations\n", worst, kSamples);
}

TEST(FusedAngles, RotmatFusedRotmatRoundTrip) {
    std::mt19937_64 rng(13);
    for (int i = 0; i < kSamples; ++i) {
        const Matrix3d R = randomQuat(rng).toRotationMatrix();
        ASSERT_LT(matDiff(sm::rotmatFromFused(sm::fusedFromRotmat(R)), R), 1e-9) << i;
    }
}

TEST(FusedAngles, FusedQuatFusedRoundTrip) {
    std::mt19937_64 rng(14);
    for (int i = 0; i < kSamples; ++i) {
        const sm::FusedAngles f = sm::fusedFromQuat(randomQuat(rng));
        const Quaterniond q = sm::quatFromFused(f);
        const sm::FusedAngles f2 = sm::fusedFromQuat(q);
        ASSERT_NEAR(f2.fused_pitch, f.fused_pitch, 1e-9) << i;
        ASSERT_NEAR(f2.fused_roll, f.fused_roll, 1e-9) << i;
        if (yawConditioning(q) > 1e-6) {
            ASSERT_LT(angleDiff(f2.fused_yaw, f.fused_yaw), 1e-9) << i;
        }
        // hemi is only ambiguous exactly on the boundary, where both values are the same rotation.
        if (std::fabs(q.toRotationMatrix()(2, 2)) > 1e-12) {
            ASSERT_EQ(f2.hemi, f.hemi) << i;
        }
    }
}

TEST(TiltAngles, QuatTiltQuatRoundTrip) {
    std::mt19937_64 rng(15);
    for (int i = 0; i < kSamples; ++i) {
        const Quaterniond q = randomQuat(rng);
        const sm::TiltAngles t = sm::tiltFromQuat(q);
        ASSERT_GE(t.tilt_angle, 0.0);
        ASSERT_LE(t.tilt_angle, std::numbers::pi);
        ASSERT_GT(t.tilt_axis_angle, -std::numbers::pi);
        ASSERT_LE(t.tilt_axis_angle, std::numbers::pi);
        ASSERT_LT(quatDiff(sm::quatFromTilt(t), q), 1e-12) << i;
        const Matrix3d R = q.toRotationMatrix();
        ASSERT_LT(matDiff(sm::rotmatFromTilt(sm::tiltFromRotmat(R)), R), 1e-9) << i;
    }
}

TEST(TiltAngles, FusedTiltConversionsBothWays) {
    std::mt19937_64 rng(16);
    for (int i = 0; i < kSamples; ++i) {
        const Quaterniond q = randomQuat(rng);
        const sm::FusedAngles f = sm::fusedFromQuat(q);
        const sm::TiltAngles t = sm::tiltFromQuat(q);
        // fused -> tilt agrees with quat -> tilt, and tilt -> fused with quat -> fused.
        const sm::TiltAngles t2 = sm::tiltFromFused(f);
        ASSERT_LT(quatDiff(sm::quatFromTilt(t2), q), 1e-9) << i;
        const sm::FusedAngles f2 = sm::fusedFromTilt(t);
        ASSERT_NEAR(f2.fused_pitch, f.fused_pitch, 1e-12) << i;
        ASSERT_NEAR(f2.fused_roll, f.fused_roll, 1e-12) << i;
        ASSERT_LT(angleDiff(f2.fused_yaw, f.fused_yaw), 1e-15) << i;
        if (std::fabs(std::cos(t.tilt_angle)) > 1e-12) {
            ASSERT_EQ(f2.hemi, f.hemi) << i;
        }
        if (t.tilt_angle > 1e-6 && t.tilt_angle < std::numbers::pi - 1e-6 &&
            std::fabs(t.tilt_angle - std::numbers::pi / 2) > 1e-6) {
            ASSERT_NEAR(t2.tilt_angle, t.tilt_angle, 1e-9) << i;
            ASSERT_LT(angleDiff(t2.tilt_axis_angle, t.tilt_axis_angle), 1e-9) << i;
        }
    }
}

TEST(FusedAngles, EulerConversionsBothWays) {
    std::mt19937_64 rng(17);
    for (int i = 0; i < kSamples / 10; ++i) {
        const Quaterniond q = randomQuat(rng);
        const sm::EulerZYX e = sm::eulerFromQuat(q);
        ASSERT_LT(quatDiff(sm::quatFromFused(sm::fusedFromEuler(e)), q), 1e-9) << i;
        ASSERT_LT(quatDiff(sm::quatFromTilt(sm::tiltFromEuler(e)), q), 1e-12) << i;
        ASSERT_LT(quatDiff(sm::quatFromEuler(sm::eulerFromFused(sm::fusedFromQuat(q))), q), 1e-9);
        ASSERT_LT(quatDiff(sm::quatFromEuler(sm::eulerFromTilt(sm::tiltFromQuat(q))), q), 1e-12);
    }
    // Small angles: fused pitch/roll equal Euler pitch/roll to first order.
    const sm::FusedAngles f = sm::fusedFromEuler({0.0, 1e-4, -2e-4});
    EXPECT_NEAR(f.fused_pitch, 1e-4, 1e-11);
    EXPECT_NEAR(f.fused_roll, -2e-4, 1e-11);
}

// --- Quaternion path vs rotation matrix path -----------------------------------------------------

TEST(FusedAngles, QuatPathMatchesRotmatPath) {
    std::mt19937_64 rng(18);
    for (int i = 0; i < kSamples; ++i) {
        const Quaterniond q = randomQuat(rng);
        const Matrix3d R = q.toRotationMatrix();
        const sm::FusedAngles fq = sm::fusedFromQuat(q), fr = sm::fusedFromRotmat(R);
        ASSERT_NEAR(fq.fused_pitch, fr.fused_pitch, 1e-12) << i;
        ASSERT_NEAR(fq.fused_roll, fr.fused_roll, 1e-12) << i;
        if (std::fabs(R(2, 2)) > 1e-12) {
            ASSERT_EQ(fq.hemi, fr.hemi) << i;
        }
        if (yawConditioning(q) > 1e-6) {
            ASSERT_LT(angleDiff(fq.fused_yaw, fr.fused_yaw), 1e-9) << i;
            ASSERT_LT(angleDiff(sm::fusedYawOfQuat(q), sm::fusedYawOfRotmat(R)), 1e-9) << i;
        }
        const sm::TiltAngles tq = sm::tiltFromQuat(q), tr = sm::tiltFromRotmat(R);
        ASSERT_NEAR(tq.tilt_angle, tr.tilt_angle, 1e-9) << i;
        if (tq.tilt_angle > 1e-6) {
            ASSERT_LT(angleDiff(tq.tilt_axis_angle, tr.tilt_axis_angle), 1e-9);
        }
        ASSERT_LT(matDiff(sm::rotmatFromFused(fq), sm::quatFromFused(fr).toRotationMatrix()), 1e-9);
    }
}

TEST(FusedAngles, YawFromRotmatEveryTraceBranch) {
    // Rotations whose largest quaternion component is w, x, y and z in turn.
    const double yaw = 0.8;
    for (const Vector3d& axis : {Vector3d(0.3, 0.2, 1.0), Vector3d(1, 0.1, 0.2),
                                 Vector3d(0.1, 1, 0.3), Vector3d(0.2, 0.1, 1)}) {
        for (double ang : {0.5, 2.5, 3.1}) {
            const Quaterniond q = sm::quatFromYaw(yaw) * AngleAxisd(ang, axis.normalized());
            EXPECT_LT(angleDiff(sm::fusedYawOfRotmat(q.toRotationMatrix()), sm::fusedYawOfQuat(q)),
                      1e-13);
        }
    }
}

// --- Singular and boundary cases -----------------------------------------------------------------

TEST(FusedAngles, HemisphereBoundary) {
    // alpha = pi/2 exactly: on the boundary cos(alpha) = sqrt(1 - sin^2 theta - sin^2 phi) loses
    // half the digits for a generic gamma (see fused_angles.hpp), so the bound is sqrt(eps) there;
    // for gamma on an axis (pure pitch or pure roll to 90 degrees) it stays exact.
    for (double yaw : {0.0, 1.0, -2.7}) {
        for (double gamma = -std::numbers::pi; gamma <= std::numbers::pi;
             gamma += std::numbers::pi / 12) {
            const sm::TiltAngles t{yaw, gamma, std::numbers::pi / 2};
            const Quaterniond q = sm::quatFromTilt(t);
            const double d = quatDiff(sm::quatFromFused(sm::fusedFromQuat(q)), q);
            const bool on_axis = std::fabs(std::sin(2 * gamma)) < 1e-12;
            EXPECT_LT(d, on_axis ? 1e-15 : 2e-8) << yaw << " " << gamma;
            EXPECT_LT(quatDiff(sm::quatFromTilt(sm::tiltFromQuat(q)), q), 1e-15);
            // Just off the boundary both hemispheres are distinguished and exact to 1e-9.
            for (double da : {-1e-6, 1e-6, -1e-4, 1e-4}) {
                const Quaterniond qn = sm::quatFromTilt({yaw, gamma, std::numbers::pi / 2 + da});
                const sm::FusedAngles f = sm::fusedFromQuat(qn);
                EXPECT_EQ(f.hemi, da < 0.0);
                EXPECT_LT(quatDiff(sm::quatFromFused(f), qn), 1e-9) << gamma << " " << da;
            }
        }
    }
}

TEST(FusedAngles, UpsideDownAlphaPi) {
    for (double gamma : {0.0, 0.7, -2.0, std::numbers::pi}) {
        // Exactly upside down: w = z = 0, fused yaw is defined as 0.
        const Quaterniond q = sm::quatFromTilt(gamma, std::numbers::pi);
        const sm::FusedAngles f = sm::fusedFromQuat(q);
        EXPECT_FALSE(f.hemi);
        EXPECT_NEAR(std::fabs(sm::wrapAngle(f.fused_yaw)), 0.0, 1e-15);
        EXPECT_NEAR(f.fused_pitch, 0.0, 1e-15);
        EXPECT_NEAR(f.fused_roll, 0.0, 1e-15);
        EXPECT_LT(quatDiff(sm::quatFromTilt(sm::tiltFromQuat(q)), q), 1e-15);
        EXPECT_NEAR(sm::tiltFromQuat(q).tilt_angle, std::numbers::pi, 1e-15);
        // Near upside down (and with a yaw) the rotation still round-trips through both forms.
        for (double eps : {1e-12, 1e-9, 1e-6}) {
            const Quaterniond qn =
                sm::quatFromYaw(0.4) * sm::quatFromTilt(gamma, std::numbers::pi - eps);
            EXPECT_LT(quatDiff(sm::quatFromFused(sm::fusedFromQuat(qn)), qn), 1e-9) << eps;
            EXPECT_LT(quatDiff(sm::quatFromTilt(sm::tiltFromQuat(qn)), qn), 1e-12) << eps;
            const Matrix3d R = qn.toRotationMatrix();
            EXPECT_LT(matDiff(sm::rotmatFromFused(sm::fusedFromRotmat(R)), R), 1e-9) << eps;
        }
    }
    EXPECT_LT(quatDiff(sm::quatFromFused({0.0, 0.0, 0.0, false}), Quaterniond(0, 1, 0, 0)), 1e-15);
}

TEST(FusedAngles, TinyAngles) {
    for (double a : {1e-15, 1e-12, 1e-9, 1e-6}) {
        for (double gamma : {0.0, 1.0, -2.5}) {
            const sm::TiltAngles t{0.3, gamma, a};
            const Quaterniond q = sm::quatFromTilt(t);
            const sm::TiltAngles t2 = sm::tiltFromQuat(q);
            EXPECT_NEAR(t2.tilt_angle, a, 1e-15 * a + 1e-30) << a;
            EXPECT_LT(angleDiff(t2.tilt_axis_angle, gamma), 1e-9) << a;
            const sm::FusedAngles f = sm::fusedFromQuat(q);
            EXPECT_NEAR(f.fused_pitch, std::asin(std::sin(a) * std::sin(gamma)), 1e-14 * a);
            EXPECT_NEAR(f.fused_roll, std::asin(std::sin(a) * std::cos(gamma)), 1e-14 * a);
            const sm::TiltAngles t3 = sm::tiltFromFused(f);
            EXPECT_NEAR(t3.tilt_angle, a, 1e-14 * a);
            EXPECT_LT(quatDiff(sm::quatFromFused(f), q), 1e-15);
        }
    }
}

TEST(FusedAngles, ImpossiblePitchRollPairGoesToBoundary) {
    // sin^2(1.2) + sin^2(1.0) > 1: no such orientation; treated as alpha = pi/2.
    const Quaterniond q = sm::quatFromFused({0.5, 1.2, 1.0, true});
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_NEAR(sm::tiltFromQuat(q).tilt_angle, std::numbers::pi / 2, 1e-15);
    EXPECT_LT(angleDiff(sm::fusedYawOfQuat(q), 0.5), 1e-15);
}

// --- Yaw removal and tilt helpers ----------------------------------------------------------------

TEST(FusedAngles, RemoveAndReplaceFusedYaw) {
    std::mt19937_64 rng(19);
    for (int i = 0; i < kSamples; ++i) {
        const Quaterniond q = randomQuat(rng);
        const Quaterniond qt = sm::removeFusedYaw(q);
        ASSERT_NEAR(qt.norm(), 1.0, 1e-15);
        ASSERT_GE(qt.w(), 0.0);
        ASSERT_EQ(qt.z(), 0.0);
        // Same tilt: world z in body coordinates unchanged.
        ASSERT_LT((qt.conjugate() * Vector3d::UnitZ() - q.conjugate() * Vector3d::UnitZ())
                      .cwiseAbs()
                      .maxCoeff(),
                  1e-12);
        ASSERT_LT(quatDiff(sm::quatFromYaw(sm::fusedYawOfQuat(q)) * qt, q), 1e-12) << i;
        const Quaterniond qy = sm::withFusedYaw(q, 1.234);
        if (yawConditioning(q) > 1e-9) {
            ASSERT_LT(angleDiff(sm::fusedYawOfQuat(qy), 1.234), 1e-9);
        }
        const Matrix3d R = q.toRotationMatrix();
        ASSERT_LT(matDiff(sm::removeFusedYaw(R), qt.toRotationMatrix()), 1e-9) << i;
    }
    // Upside down: yaw is 0 by definition, so the rotation is its own tilt.
    const Quaterniond qd(0.0, 0.6, 0.8, 0.0);
    EXPECT_LT(quatDiff(sm::removeFusedYaw(qd), qd), 1e-16);
}

TEST(FusedAngles, TiltQuaternions) {
    for (double gamma : {0.0, 0.4, -1.9, std::numbers::pi}) {
        for (double alpha : {0.0, 0.3, std::numbers::pi / 2, 2.9, std::numbers::pi}) {
            const Quaterniond expected(
                AngleAxisd(alpha, Vector3d(std::cos(gamma), std::sin(gamma), 0.0)));
            EXPECT_LT(quatDiff(sm::quatFromTilt(gamma, alpha), expected), 1e-15);
            EXPECT_LT(quatDiff(sm::quatFromTilt({0.0, gamma, alpha}), expected), 1e-15);
        }
    }
    // Tilt from an "up" measurement equals the yaw-free part of the orientation.
    std::mt19937_64 rng(20);
    for (int i = 0; i < kSamples; ++i) {
        const Quaterniond q = randomQuat(rng);
        const Vector3d up = 9.81 * (q.conjugate() * Vector3d::UnitZ());
        if (yawConditioning(q) < 1e-6) continue;
        ASSERT_LT(quatDiff(sm::tiltQuatFromUpVector(up), sm::removeFusedYaw(q)), 1e-9) << i;
    }
    EXPECT_LT(quatDiff(sm::tiltQuatFromUpVector(-Vector3d::UnitZ()), Quaterniond(0, 1, 0, 0)),
              1e-16);
    EXPECT_LT(quatDiff(sm::tiltQuatFromUpVector(Vector3d(0, 0, 3)), Quaterniond::Identity()),
              1e-16);
}
