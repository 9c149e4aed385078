// Joint names of the kid-size robot (config/robots/kid/robot.urdf) in the project-wide q order
// (docs/CONTRIBUTING-helpers.md): legs (hip yaw, roll, pitch, knee, ankle pitch, roll), then arms.
#pragma once

#include <string>
#include <vector>

namespace stride::model {

inline std::vector<std::string> kidJointOrder() {
    return {"left_hip_yaw",         "left_hip_roll",       "left_hip_pitch",
            "left_knee_pitch",      "left_ankle_pitch",    "left_ankle_roll",
            "right_hip_yaw",        "right_hip_roll",      "right_hip_pitch",
            "right_knee_pitch",     "right_ankle_pitch",   "right_ankle_roll",
            "left_shoulder_pitch",  "left_shoulder_roll",  "left_elbow_pitch",
            "right_shoulder_pitch", "right_shoulder_roll", "right_elbow_pitch"};
}

}  // namespace stride::model
