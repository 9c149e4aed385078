// Halt pose of the central pattern generated gait (fused-angle paper §III-C): the configured
// standing pose in the abstract space, from which every gait waveform is an additive offset, plus
// the joint compliances (efforts) the gait commands.
#pragma once

#include <algorithm>
#include <array>
#include <vector>

#include "stride/gait/pose_spaces.hpp"

namespace stride::gait {

/// The left limbs' halt pose in the abstract space; the right limbs are its mirror image (the
/// lateral angles change sign). Defaults: the kid robot's robot.yaml halt pose (knee 0.5 rad,
/// hip roll 0.03 rad outwards, elbows 0.3 rad bent), feet flat and parallel to the trunk.
struct HaltPoseParams {
    double leg_extension = 0.0311;  ///< eta, 1 - cos(0.25)
    double leg_angle_x_rad = 0.03;  ///< outwards (left leg: +x)
    double leg_angle_y_rad = 0.0;   ///< + = feet backwards
    double leg_angle_z_rad = 0.0;   ///< + = toes outwards (left leg: +z)
    double foot_angle_x_rad = 0.0;
    double foot_angle_y_rad = 0.0;
    double arm_extension = 0.0112;   ///< 1 - cos(0.15)
    double arm_angle_x_rad = 0.1;    ///< outwards
    double arm_angle_y_rad = -0.15;  ///< + = hands backwards
    /// Unmirrored biases added to both legs (trims, e.g. of a sideways-leaning robot).
    double leg_angle_x_bias_rad = 0.0;
    double foot_angle_x_bias_rad = 0.0;

    /// Config section cpg.halt_pose.
    template <class V>
    void describe(V& v) {
        v.param("leg_extension", leg_extension, {-0.1, 0.5}, "1", "eta, leg shortening");
        v.param("leg_angle_x_rad", leg_angle_x_rad, {-0.3, 0.5}, "rad", "leg roll, outwards");
        v.param("leg_angle_y_rad", leg_angle_y_rad, {-0.5, 0.5}, "rad", "leg pitch, + = back");
        v.param("leg_angle_z_rad", leg_angle_z_rad, {-0.5, 0.5}, "rad", "leg yaw, + = toes out");
        v.param("foot_angle_x_rad", foot_angle_x_rad, {-0.3, 0.3}, "rad", "foot roll");
        v.param("foot_angle_y_rad", foot_angle_y_rad, {-0.3, 0.3}, "rad", "foot pitch");
        v.param("arm_extension", arm_extension, {0.0, 0.8}, "1", "arm shortening");
        v.param("arm_angle_x_rad", arm_angle_x_rad, {-0.5, 1.0}, "rad", "arm roll, outwards");
        v.param("arm_angle_y_rad", arm_angle_y_rad, {-1.0, 1.0}, "rad", "arm pitch, + = back");
        v.param("leg_angle_x_bias_rad", leg_angle_x_bias_rad, {-0.2, 0.2}, "rad",
                "unmirrored leg roll trim");
        v.param("foot_angle_x_bias_rad", foot_angle_x_bias_rad, {-0.2, 0.2}, "rad",
                "unmirrored foot roll trim");
    }
};

/// Abstract halt pose from its parameters (left limbs as given, right limbs mirrored).
AbstractPose haltPose(const HaltPoseParams& p);

/// Per-joint compliance (effort in [0, 1], fraction of the full P gain), mirrored per leg/arm.
/// Defaults: the igus halt efforts (hip yaw 0.65, hip roll 0.8, hip pitch 0.8, knee 0.8, ankle
/// pitch 1.0, ankle roll 0.65, arms 0.2).
struct CompliancePerJoint {
    std::array<double, 6> leg = {0.65, 0.8, 0.8, 0.8, 1.0, 0.65};  ///< canonical leg order
    std::array<double, 3> arm = {0.2, 0.2, 0.2};                   ///< shoulder pitch, roll, elbow

    /// The 18 compliances in the project-wide joint order.
    std::array<double, 18> toArray() const;

    /// Config section cpg.compliance: the YAML lists `leg: [6]` and `arm: [3]`, each effort in
    /// [0, 1].
    template <class V>
    void describe(V& v) {
        std::vector<double> leg_v(leg.begin(), leg.end());
        std::vector<double> arm_v(arm.begin(), arm.end());
        v.vector("leg", leg_v, {0.0, 1.0}, "1", "leg efforts, canonical leg order");
        v.vector("arm", arm_v, {0.0, 1.0}, "1", "arm efforts: shoulder pitch, roll, elbow");
        std::copy(leg_v.begin(), leg_v.end(), leg.begin());
        std::copy(arm_v.begin(), arm_v.end(), arm.begin());
    }
};

/// Smooth blend between two poses in the joint space, t in [0, 1] (smoothstep, C1 at both ends):
/// used to move from the power-on pose into the gait's halt pose.
JointPose blendJoint(const JointPose& from, const JointPose& to, double t);

/// 3 t^2 - 2 t^3 on [0, 1], clamped outside: value and slope continuous at both ends.
double smoothstep(double t);
/// Its derivative with respect to t (0 outside [0, 1]).
double smoothstepSlope(double t);

}  // namespace stride::gait
