// walking_control: the gait process. Reads EST_STATE, WALK_CMD, STEP_PLAN; writes JOINT_CMD and
// GAIT_STATE. The controller (walking_control.controller) is a stride::node::Process class each:
// cpg and halt (cpg_control.hpp); for torque-controlled robots pd_gravity (pd_gravity.hpp) and the
// steering paper's zmp and classical laws (hzd_control.hpp).

#include "walking_control.hpp"

#include <string>

#include "cpg_control.hpp"
#include "hzd_control.hpp"
#include "pd_gravity.hpp"
#include "stride/node/options.hpp"
#include "stride/node/robot_info.hpp"

namespace stride::walking_control {

node::ProcessSpec walkingControlSpec(const node::ProcessArgs& args) {
    const std::string name = "walking_control";
    auto cfg = node::loadProcessSection(args, name);
    auto opts = node::nodeOptions(name, args, cfg);
    auto robot = node::loadRobotInfo(args.robot_dir);
    const std::string controller = cfg.get<std::string>("controller", "cpg");
    const bool hzd_law = controller == "zmp" || controller == "classical";  // hzd_control.hpp
    if (controller != "cpg" && controller != "halt" && controller != "pd_gravity" && !hzd_law)
        throw common::ConfigError("walking_control.controller: unknown controller '" + controller +
                                  "' (cpg, halt, pd_gravity, zmp, classical)");
    // Every controller's settings are read (and checked), whichever runs.
    const auto cpg = cpgControlSettings(cfg, controller == "cpg");
    const auto pd_gravity = pdGravitySettings(cfg.optionalSection("pd_gravity"));
    const auto hzd = hzdControlSettings(cfg.optionalSection("hzd"));
    cfg.finish();
    node::saveResolvedConfig(args, name, cfg);

    // The controller: one Process class each.
    if (controller == "pd_gravity") return {opts, pdGravityFactory(robot, pd_gravity)};
    if (hzd_law) return {opts, hzdControlFactory(robot, hzdLaw(controller), hzd)};
    return {opts, cpgControlFactory(robot, cpg, controller)};
}

}  // namespace stride::walking_control
