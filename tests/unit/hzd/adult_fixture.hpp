// The adult robot with its committed reference gait (config/robots/adult/), for the tests that run
// the rigid-model closed loop.
#pragma once

#include <string>

#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/gait_evaluator.hpp"
#include "stride/hzd/reference_gait.hpp"

namespace stride::hzd::test {

struct Adult {
    static std::string dir() { return std::string(STRIDE_SOURCE_DIR) + "/config/robots/adult/"; }
    model::RobotModel model = model::RobotModel::fromUrdfFile(dir() + "robot.urdf");
    BipedRoles roles{model, LegNames::withPrefix("left_"), LegNames::withPrefix("right_")};
    ReferenceGait ref = ReferenceGait::readFile(dir() + "reference_gait.txt");
    SoleGeometry sole = soleOf(robot::loadRobotYaml(dir() + "robot.yaml").body);
};

inline const Adult& adult() {
    static const Adult a;
    return a;
}

}  // namespace stride::hzd::test
