#pragma once
// The kid-size robot for the estimation tests: its URDF model and the halt pose of
// config/robots/kid/robot.yaml (bent knees, flat feet, upright trunk).

#include <Eigen/Core>

#include <string>

#include "stride/model/kid_robot.hpp"
#include "stride/model/robot_model.hpp"

namespace stride::testing {

inline const model::RobotModel& kid() {
    static const model::RobotModel m = model::RobotModel::fromUrdfFile(
        std::string(STRIDE_SOURCE_DIR) + "/config/robots/kid/robot.urdf", model::kidJointOrder());
    return m;
}

inline int idx(const std::string& joint) {
    return kid().jointIndex(joint);
}

inline Eigen::VectorXd haltPose() {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(kid().numDofs());
    for (const char* side : {"left", "right"}) {
        const std::string s(side);
        q[idx(s + "_hip_pitch")] = -0.25;
        q[idx(s + "_knee_pitch")] = 0.5;
        q[idx(s + "_ankle_pitch")] = -0.25;
    }
    return q;
}

}  // namespace stride::testing
