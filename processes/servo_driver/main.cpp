// servo_driver: JOINT_CMD -> SERVO_CMD, SERVO_STATE -> JOINT_STATE (servo_driver.cpp).
#include "servo_driver.hpp"

int main(int argc, char** argv) {
    return stride::node::processMain("servo_driver", "Stride servo driver", argc, argv,
                                     stride::processes::servoDriverSpec);
}
