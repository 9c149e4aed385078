#pragma once
// Shared helpers of the simulator tests: the kid-size robot's files and parameters.

#include "stride/sim/robot_config.hpp"
#include "stride/sim/world.hpp"

#include <string>

namespace stride::sim::test {

inline std::string kidDir() {
    return std::string(STRIDE_SOURCE_DIR) + "/config/robots/kid";
}
inline std::string kidYaml() {
    return kidDir() + "/robot.yaml";
}
inline std::string kidUrdf() {
    return kidDir() + "/robot.urdf";
}

inline const RobotConfig& kidConfig() {
    static const RobotConfig rc = loadRobotConfig(kidYaml());
    return rc;
}

// WorldParams of the kid robot in its halt pose.
inline WorldParams kidParams() {
    return worldParamsFromRobotConfig(kidConfig());
}

}  // namespace stride::sim::test
