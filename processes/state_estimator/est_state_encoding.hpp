#pragma once
// EST_STATE from estimation::StateEstimatorOutput (the state_estimator process's wire format).

#include <stride/est_state_t.hpp>

#include <string>
#include <vector>

#include "stride/estimation/state_estimator.hpp"

namespace stride::processes {

/// Writes `out` into `m`; the kinematic and stance fields keep their last values when `out` has
/// none (zero before the first joint state / with the stance frame off). `joint_names`: robot.yaml
/// order, the order of out.q.
void encodeEstState(const estimation::StateEstimatorOutput& out,
                    const std::vector<std::string>& joint_names, est_state_t& m);

/// EST_STATE_BASELINE: `m` (an EST_STATE) with the plain complementary filter's attitude and
/// gyro bias.
void encodeBaseline(const estimation::StateEstimatorOutput& out, est_state_t& m);

}  // namespace stride::processes
