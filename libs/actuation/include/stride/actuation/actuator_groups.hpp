#pragma once
// Actuator parameters per joint: one default set and named groups of joints that override it
// (e.g. the leg servos and the smaller arm servos of the kid-size robot, whose torque constants
// differ by a factor of 2.7: one parameter set for all would mis-scale the feed-forward offsets of
// eq. (3) on the arms).

#include <string>
#include <vector>

#include "stride/actuation/actuator_control.hpp"

namespace stride::actuation {

struct ActuatorGroup {
    std::string name;                 // for error messages
    std::vector<std::string> joints;  // joint names
    ActuatorParams params;
};

// Parameters for each of `joint_names` (same order): the group's set for a joint listed in a group,
// `defaults` otherwise. Throws std::invalid_argument naming the group and joint when a group lists
// an unknown joint, or a joint is in two groups.
std::vector<ActuatorParams> paramsPerJoint(const std::vector<std::string>& joint_names,
                                           const ActuatorParams& defaults,
                                           const std::vector<ActuatorGroup>& groups);

}  // namespace stride::actuation
