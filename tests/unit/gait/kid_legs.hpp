// The kid robot's two legs (analytic leg kinematics from its URDF), shared by the gait tests.
#pragma once

#include <string>

#include "stride/model/kid_robot.hpp"
#include "stride/model/leg_kinematics.hpp"
#include "stride/model/robot_model.hpp"

namespace stride::gait::test {

struct KidLegs {
    model::RobotModel m;
    model::LegKinematics left, right;
    static model::LegKinematics leg(const model::RobotModel& m, const std::string& side) {
        model::LegKinematicsParams p;
        p.foot_link = side + "_foot";
        return model::LegKinematics::fromModel(m, model::LegJointNames::withPrefix(side + "_"), p);
    }
    KidLegs()
        : m(model::RobotModel::fromUrdfFile(
              std::string(STRIDE_SOURCE_DIR) + "/config/robots/kid/robot.urdf",
              model::kidJointOrder())),
          left(leg(m, "left")),
          right(leg(m, "right")) {}
};

/// Built once per test binary.
inline const KidLegs& legs() {
    static const KidLegs k;
    return k;
}

}  // namespace stride::gait::test
