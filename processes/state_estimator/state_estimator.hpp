#pragma once
// state_estimator as a hostable process (stride::node::Process): IMU + JOINT_STATE + GAIT_STATE +
// CALIB_CMD -> EST_STATE (and EST_STATE_BASELINE). See state_estimator.cpp.

#include "stride/node/process.hpp"

namespace stride::processes {

// Loads and checks state_estimator's configuration, the robot and its calibration file; the
// factory builds the estimator.
node::ProcessSpec stateEstimatorSpec(const node::ProcessArgs& args);

}  // namespace stride::processes
