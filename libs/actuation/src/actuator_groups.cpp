#include "stride/actuation/actuator_groups.hpp"

#include <algorithm>
#include <stdexcept>

namespace stride::actuation {

std::vector<ActuatorParams> paramsPerJoint(const std::vector<std::string>& joint_names,
                                           const ActuatorParams& defaults,
                                           const std::vector<ActuatorGroup>& groups) {
    std::vector<ActuatorParams> out(joint_names.size(), defaults);
    std::vector<const ActuatorGroup*> owner(joint_names.size(), nullptr);
    for (const auto& g : groups) {
        for (const auto& j : g.joints) {
            const auto it = std::find(joint_names.begin(), joint_names.end(), j);
            if (it == joint_names.end())
                throw std::invalid_argument("actuator group '" + g.name + "': unknown joint '" + j +
                                            "' (not a joint of the robot)");
            const auto i = static_cast<std::size_t>(it - joint_names.begin());
            if (owner[i] != nullptr)
                throw std::invalid_argument("actuator group '" + g.name + "': joint '" + j +
                                            "' is already in group '" + owner[i]->name + "'");
            owner[i] = &g;
            out[i] = g.params;
        }
    }
    return out;
}

}  // namespace stride::actuation
