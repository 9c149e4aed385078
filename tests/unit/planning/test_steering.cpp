// Event-based steering (steering paper §7.3–7.4): eq. (49), (51), (53), (54)–(55), and the three
// targets closed over a kinematic step model (a unicycle that turns by the steering's yaw change
// at each step and then walks one step length along its new direction).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stride/math/rotations.hpp"
#include "stride/planning/steering.hpp"

namespace sp = stride::planning;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Unicycle {
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    double q0 = 0.0;
    // One step: turn, then advance `step_m` along the new direction (a turn first is the gait's
    // order: the swing foot lands rotated, the next step goes along it).
    void step(double turn_rad, double step_m) {
        q0 = stride::math::wrapAngle(q0 + turn_rad);
        p += step_m * Eigen::Vector2d(std::cos(q0), std::sin(q0));
    }
};

}  // namespace

TEST(Steering, WrapAndWalkingDirectionEq39) {
    EXPECT_NEAR(stride::math::wrapAngle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
    EXPECT_NEAR(stride::math::wrapAngle(-std::numbers::pi), std::numbers::pi, 1e-12);  // (−π, π]
    EXPECT_NEAR(stride::math::wrapAngle(-3 * std::numbers::pi / 2), std::numbers::pi / 2, 1e-12);
    EXPECT_NEAR(sp::walkingDirection(0.2, 0.1), 0.15, 1e-12);
    // Across ±π the mean is the half-way direction, not 0.
    EXPECT_NEAR(std::abs(sp::walkingDirection(std::numbers::pi - 0.1, -std::numbers::pi + 0.1)),
                std::numbers::pi, 1e-12);
    EXPECT_NEAR(sp::walkingDirection(std::numbers::pi - 0.1, -std::numbers::pi + 0.3),
                -std::numbers::pi + 0.1, 1e-12);
}

TEST(Steering, DestinationQuadrantsEq54) {
    const Eigen::Vector2d o(1.0, -2.0);
    struct Case {
        double dx, dy, expected;
    };
    // Each quadrant and the axes: x^d − x ≥ 0 gives arctan, else π + arctan (so angles in
    // (−π/2, 3π/2)); same direction as atan2 modulo 2π.
    const Case cases[] = {{1, 1, std::numbers::pi / 4},
                          {-1, 1, 3 * std::numbers::pi / 4},
                          {-1, -1, 5 * std::numbers::pi / 4},
                          {1, -1, -std::numbers::pi / 4},
                          {2, 0, 0.0},
                          {-2, 0, std::numbers::pi},
                          {0, 3, std::numbers::pi / 2},
                          {0, -3, -std::numbers::pi / 2},
                          {6, 1, std::atan(1.0 / 6)},
                          {-0.5, 2, std::numbers::pi + std::atan(-4.0)}};
    for (const auto& c : cases) {
        const double q = sp::destinationTarget(o + Eigen::Vector2d(c.dx, c.dy), o);
        EXPECT_NEAR(q, c.expected, 1e-12) << c.dx << "," << c.dy;
        EXPECT_NEAR(stride::math::wrapAngle(q - std::atan2(c.dy, c.dx)), 0.0, 1e-12);
    }
    EXPECT_EQ(sp::destinationTarget(o, o), 0.0);
}

TEST(Steering, SaturationEq51AndDirectionEq49) {
    const double qs = 9 * kDeg;
    EXPECT_EQ(sp::saturateDirectionError(0.05, qs), 0.05);
    EXPECT_EQ(sp::saturateDirectionError(0.5, qs), qs);
    EXPECT_EQ(sp::saturateDirectionError(-0.5, qs), -qs);
    EXPECT_EQ(sp::directionTarget(1.2), 1.2);

    sp::SteeringParams p;
    EXPECT_NEAR(p.saturation_rad, 9 * kDeg, 1e-15);
    sp::SteeringTarget t;
    t.mode = sp::SteeringMode::kDirection;
    t.direction_rad = 30 * kDeg;
    sp::SteeringInput in;
    in.walking_direction_rad = 0.0;
    auto o = sp::steer(p, t, in);
    EXPECT_TRUE(o.active);
    EXPECT_NEAR(o.error_rad, -30 * kDeg, 1e-12);  // eq. (50)
    EXPECT_NEAR(o.saturated_rad, -9 * kDeg, 1e-12);
    EXPECT_NEAR(o.turn_rad, 9 * kDeg, 1e-12);  // turn left, at most Q_sat
    in.walking_direction_rad = 25 * kDeg;
    o = sp::steer(p, t, in);
    EXPECT_NEAR(o.turn_rad, 5 * kDeg, 1e-12);  // within Q_sat: the whole error
    p.turn_gain = 0.5;
    EXPECT_NEAR(sp::steer(p, t, in).turn_rad, 2.5 * kDeg, 1e-12);

    t.mode = sp::SteeringMode::kNone;
    o = sp::steer(p, t, in);
    EXPECT_FALSE(o.active);
    EXPECT_EQ(o.turn_rad, 0.0);
}

TEST(Steering, DoorTargetEq53) {
    EXPECT_NEAR(sp::doorTarget(-0.5, 0.8, 0.0), -0.4, 1e-12);
    EXPECT_NEAR(sp::doorTarget(-0.5, 0.8, -0.5), 0.0, 1e-12);
    EXPECT_NEAR(sp::doorTarget(-0.5, 0.8, 1.0), -1.2, 1e-12);
    EXPECT_NEAR(sp::doorTarget(-0.5, 0.8, 3.0), -std::numbers::pi / 2, 1e-12);  // held at ±π/2
}

// C = 180° (paper Fig. 21–22): the walking direction turns at Q_sat per step and settles at π.
TEST(Steering, DirectionTurnsRoundAtQsatPerStep) {
    sp::SteeringParams p;
    sp::SteeringTarget t;
    t.mode = sp::SteeringMode::kDirection;
    t.direction_rad = std::numbers::pi;
    Unicycle u;
    int steps_saturated = 0;
    for (int k = 0; k < 40; ++k) {
        const auto o = sp::steer(p, t, {u.p, u.q0});
        EXPECT_LE(std::abs(o.turn_rad), p.saturation_rad + 1e-12);
        if (std::abs(std::abs(o.turn_rad) - p.saturation_rad) < 1e-12) ++steps_saturated;
        u.step(o.turn_rad, 0.05);
    }
    EXPECT_EQ(steps_saturated, 20);  // 180° / 9° per step
    EXPECT_NEAR(std::abs(u.q0), std::numbers::pi, 1e-9);
}

// Door at y = −0.5 with k1 = 0.8 (paper Fig. 24–25) from several starts: y → −0.5, q0 → 0.
TEST(Steering, DoorConvergesOnAUnicycleOverSteps) {
    sp::SteeringParams p;
    sp::SteeringTarget t;
    t.mode = sp::SteeringMode::kDoor;
    t.door_y_m = -0.5;
    t.door_gain = 0.8;
    struct Start {
        double y, q0;
    };
    for (const Start s : {Start{0.0, 0.0}, Start{0.5, 0.3}, Start{-1.5, -0.4}, Start{2.0, 1.0}}) {
        Unicycle u;
        u.p.y() = s.y;
        u.q0 = s.q0;
        double err0 = std::abs(u.p.y() - t.door_y_m);
        for (int k = 0; k < 400; ++k) u.step(sp::steer(p, t, {u.p, u.q0}).turn_rad, 0.05);
        EXPECT_NEAR(u.p.y(), t.door_y_m, 1e-3) << "start y " << s.y;
        EXPECT_NEAR(u.q0, 0.0, 1e-3) << "start y " << s.y;
        EXPECT_GT(u.p.x(), 10.0);  // it walked on along +x
        EXPECT_GT(err0, 0.4);
    }
}

// Destinations (6, 1) and (6, −1) (paper Fig. 26), one behind the robot (the π branch of eq. 54)
// and one beside it: each reached within the arrival radius, where the steering stops turning.
TEST(Steering, DestinationReachedOnAUnicycle) {
    sp::SteeringParams p;
    for (const Eigen::Vector2d& d : {Eigen::Vector2d(6, 1), Eigen::Vector2d(6, -1),
                                     Eigen::Vector2d(-2, 1), Eigen::Vector2d(0.2, -1.5)}) {
        sp::SteeringTarget t;
        t.mode = sp::SteeringMode::kDestination;
        t.destination_m = d;
        Unicycle u;
        bool reached = false;
        for (int k = 0; k < 600 && !reached; ++k) {
            const auto o = sp::steer(p, t, {u.p, u.q0});
            reached = o.reached;
            if (reached) {
                EXPECT_FALSE(o.active);
                EXPECT_EQ(o.turn_rad, 0.0);
                EXPECT_LE(o.distance_m, p.arrival_radius_m);
            }
            u.step(o.turn_rad, 0.05);
        }
        EXPECT_TRUE(reached) << d.transpose();
    }
}

TEST(Steering, ValidateRejectsOutOfRange) {
    sp::SteeringParams p;
    EXPECT_NO_THROW(sp::validate(p));
    p.saturation_rad = 0.0;
    EXPECT_THROW(sp::validate(p), std::invalid_argument);
    p = {};
    p.turn_gain = 1.5;
    EXPECT_THROW(sp::validate(p), std::invalid_argument);
    sp::SteeringTarget t;
    t.mode = sp::SteeringMode::kDoor;
    t.door_gain = 1.0;  // eq. (53): 0 < k1 < 1
    EXPECT_THROW(sp::validate(t), std::invalid_argument);
    t.door_gain = 0.8;
    EXPECT_NO_THROW(sp::validate(t));
    t.destination_m.x() = std::nan("");
    EXPECT_THROW(sp::validate(t), std::invalid_argument);
}
