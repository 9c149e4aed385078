#pragma once
// state_estimator as a hostable process (stride::node::Process): IMU + JOINT_STATE + GAIT_STATE +
// CALIB_CMD -> EST_STATE (and EST_STATE_BASELINE) through estimation::StateEstimator. See
// state_estimator.cpp.

#include <string>

#include "stride/estimation/state_estimator.hpp"
#include "stride/node/process.hpp"

namespace stride::processes {

// The state_estimator config section (config/processes.yaml lists only what differs from these
// defaults, and rate_hz, a node option).
struct StateEstimatorProcessParams {
    std::string calibration_file;  // "": <robot>/calibration.yaml
    bool publish_baseline = true;
    estimation::StateEstimatorParams estimator;
    template <class V>
    void describe(V& v) {
        v.text("calibration_file", calibration_file,
               "IMU calibration file, read at start-up and written by CALIB_CMD; \"\": "
               "<robot>/calibration.yaml");
        v.flag("publish_baseline", publish_baseline,
               "EST_STATE_BASELINE: the plain complementary filter (accuracy baseline)");
        estimator.describe(v);
    }
};

// Loads and checks state_estimator's configuration, the robot and its calibration file; the
// factory builds the estimator.
node::ProcessSpec stateEstimatorSpec(const node::ProcessArgs& args);

}  // namespace stride::processes
