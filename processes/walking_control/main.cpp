// walking_control: EST_STATE, WALK_CMD, STEP_PLAN -> JOINT_CMD, GAIT_STATE (walking_control.cpp).
#include "walking_control.hpp"

int main(int argc, char** argv) {
    return stride::node::processMain("walking_control", "Stride walking control", argc, argv,
                                     stride::walking_control::walkingControlSpec);
}
