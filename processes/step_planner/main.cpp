// step_planner: EST_STATE, GAIT_STATE, WALK_CMD, NAV_GOAL -> STEP_PLAN (step_planner.cpp).
#include "step_planner.hpp"

int main(int argc, char** argv) {
    return stride::node::processMain("step_planner", "Stride step planner", argc, argv,
                                     stride::processes::stepPlannerSpec);
}
