#pragma once
// sim.initial_state of the process configuration: a start in motion (WorldParams::initial_motion),
// e.g. the adult biped on its reference gait at a step start (config/overlays/adult_walk.yaml).
//   initial_state:
//     enabled: true
//     stance_foot: left              # left | right: the foot placed flat on the floor, at rest
//     foot_xy_yaw: [0, 0, 0]         # where that foot's frame is (m, m, rad)
//     joint_positions_rad: [...]     # robot.yaml joint order
//     joint_velocities_rad_s: [...]
//     hold_until_torque_command: true  # and min_hold_s (default 0.02 s)

#include "stride/common/config.hpp"
#include "stride/sim/world.hpp"

namespace stride::sim {

// Reads the section into wp (initial_joint_positions_rad, initial_base_xy_yaw, initial_motion)
// when enabled; throws common::ConfigError for a wrong length or an unknown foot.
void readInitialMotion(const common::Config& section, WorldParams& wp);

}  // namespace stride::sim
