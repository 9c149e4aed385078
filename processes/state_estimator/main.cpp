// state_estimator: IMU + JOINT_STATE + CALIB_CMD -> EST_STATE, EST_STATE_BASELINE
// (state_estimator.cpp).
#include "state_estimator.hpp"

int main(int argc, char** argv) {
    return stride::node::processMain("state_estimator", "Stride state estimator", argc, argv,
                                     stride::processes::stateEstimatorSpec);
}
