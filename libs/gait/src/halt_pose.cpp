#include "stride/gait/halt_pose.hpp"

#include <algorithm>

namespace stride::gait {

AbstractPose haltPose(const HaltPoseParams& p) {
    AbstractPose a;
    a.left_leg.extension = p.leg_extension;
    a.left_leg.angle_x = p.leg_angle_x_rad;
    a.left_leg.angle_y = p.leg_angle_y_rad;
    a.left_leg.angle_z = p.leg_angle_z_rad;
    a.left_leg.foot_angle_x = p.foot_angle_x_rad;
    a.left_leg.foot_angle_y = p.foot_angle_y_rad;
    a.left_arm.extension = p.arm_extension;
    a.left_arm.angle_x = p.arm_angle_x_rad;
    a.left_arm.angle_y = p.arm_angle_y_rad;
    a.right_leg = mirrored(a.left_leg);
    a.right_arm = mirrored(a.left_arm);
    for (auto* leg : {&a.left_leg, &a.right_leg}) {
        leg->angle_x += p.leg_angle_x_bias_rad;
        leg->foot_angle_x += p.leg_angle_x_bias_rad + p.foot_angle_x_bias_rad;
    }
    return a;
}

std::array<double, 18> CompliancePerJoint::toArray() const {
    std::array<double, 18> c{};
    for (int i = 0; i < 6; ++i) c[i] = c[6 + i] = leg[i];
    for (int i = 0; i < 3; ++i) c[12 + i] = c[15 + i] = arm[i];
    return c;
}

double smoothstep(double t) {
    t = std::clamp(t, 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

double smoothstepSlope(double t) {
    if (t <= 0.0 || t >= 1.0) return 0.0;
    return 6.0 * t * (1.0 - t);
}

JointPose blendJoint(const JointPose& from, const JointPose& to, double t) {
    const double s = smoothstep(t);
    const Eigen::VectorXd q = (1.0 - s) * from.toVector() + s * to.toVector();
    return JointPose::fromVector(q);
}

}  // namespace stride::gait
