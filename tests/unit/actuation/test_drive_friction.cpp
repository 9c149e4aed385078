// The drives' friction of eq. (2) of the fused-angle paper (actuation/drive_friction.hpp), the one
// function the simulator's servo model and the torque laws' compensation both use.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "stride/actuation/drive_friction.hpp"
#include "stride/common/config.hpp"
#include "stride/common/params.hpp"

using namespace stride;

namespace {

// The adult's knee drive and the kid's leg servo (robot.yaml servo.groups).
actuation::DriveFriction drive(double viscous, double coulomb, double stat, double stribeck) {
    actuation::DriveFriction f;
    f.viscous_nm_s_rad = viscous;
    f.coulomb_nm = coulomb;
    f.static_nm = stat;
    f.stribeck_rad_s = stribeck;
    return f;
}

}  // namespace

// At rest the full breakaway torque, far above the Stribeck velocity the viscous line plus the
// Coulomb level, and in between a blend that moves from one to the other without a jump; the
// signed friction opposes the motion with that magnitude, odd in the rate.
TEST(DriveFriction, BlendsStaticIntoCoulombPlusViscousAndOpposesTheMotion) {
    for (const auto& f :
         {drive(0.2, 0.2, 0.3, 0.1), drive(0.15, 0.06, 0.10, 0.1), drive(0.05, 0.3, 0.05, 0.02)}) {
        EXPECT_EQ(actuation::frictionMagnitude(f, 0.0), f.static_nm);
        EXPECT_EQ(actuation::signedFriction(f, 0.0), 0.0);
        const double fast = 60.0 * f.stribeck_rad_s;  // β = e^-60
        EXPECT_NEAR(actuation::frictionMagnitude(f, fast), f.viscous_nm_s_rad * fast + f.coulomb_nm,
                    1e-12);
        double previous = f.static_nm;
        for (double v = 1e-4; v < 5.0; v *= 1.5) {
            const double m = actuation::frictionMagnitude(f, v);
            const double beta = std::exp(-v / f.stribeck_rad_s);
            EXPECT_DOUBLE_EQ(
                m, f.viscous_nm_s_rad * v + f.coulomb_nm * (1.0 - beta) + f.static_nm * beta)
                << v;
            EXPECT_EQ(actuation::frictionMagnitude(f, -v), m) << v;  // even
            EXPECT_EQ(actuation::signedFriction(f, v), m) << v;
            EXPECT_EQ(actuation::signedFriction(f, -v), -m) << v;  // odd, opposing the motion
            // No jump between neighbouring rates: bounded by the slope of the terms.
            EXPECT_LE(
                std::abs(m - previous),
                (f.viscous_nm_s_rad + std::abs(f.static_nm - f.coulomb_nm) / f.stribeck_rad_s) * v)
                << v;
            previous = m;
        }
    }
}

// robot.yaml's keys, their ranges, and the defaults of a key left out.
TEST(DriveFriction, ReadsTheRobotYamlKeysWithTheirRanges) {
    const auto c = common::Config::fromString(
        "viscous_friction_nm_s_rad: 0.2\ncoulomb_friction_nm: 0.1\nstatic_friction_nm: 0.3\n");
    const auto f = common::readParams<actuation::DriveFriction>(c);
    EXPECT_EQ(f.viscous_nm_s_rad, 0.2);
    EXPECT_EQ(f.coulomb_nm, 0.1);
    EXPECT_EQ(f.static_nm, 0.3);
    EXPECT_EQ(f.stribeck_rad_s, actuation::DriveFriction{}.stribeck_rad_s);
    c.finish();
    for (const std::string bad : {"viscous_friction_nm_s_rad: -0.1", "coulomb_friction_nm: 101",
                                  "static_friction_nm: -1", "stribeck_velocity_rad_s: 0"}) {
        EXPECT_THROW(common::readParams<actuation::DriveFriction>(common::Config::fromString(bad)),
                     common::ConfigError)
            << bad;
    }
}
