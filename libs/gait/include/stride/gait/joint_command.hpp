// The joint command of a position-controlled gait from its joint pose each cycle: the power-on
// pose blended into the gait's pose at start-up, joint velocities and accelerations by
// differentiating the commanded pose (the CPG gives positions only; the feed-forward torques of
// the single support models, fused-angle paper §III-A, need q, q̇ and q̈), the accelerations
// low-passed (a second difference of a 200 Hz pose amplifies its steps), and the compliances
// blended the same way as the pose.
#pragma once

#include <Eigen/Core>

#include <array>

#include "stride/gait/halt_pose.hpp"
#include "stride/gait/pose_spaces.hpp"

namespace stride::gait {

struct JointCommandParams {
    double startup_blend_s = 1.0;         ///< power-on pose -> the gait's pose
    double acceleration_filter_s = 0.02;  ///< time constant of the q̈ low-pass (0: none)

    template <class V>
    void describe(V& v) {
        v.param("startup_blend_s", startup_blend_s, {0.0, 10.0}, "s",
                "robot.yaml halt pose -> the gait's pose (smoothstep)");
        v.param("acceleration_filter_s", acceleration_filter_s, {0.0, 1.0}, "s",
                "first-order low-pass of the differentiated joint accelerations");
    }
};

struct JointCommandInput {
    double since_start_s = 0.0;           ///< time since the first cycle
    double dt_s = 0.0;                    ///< since the previous cycle (> 0)
    JointPose pose;                       ///< the gait's pose this cycle
    std::array<double, 18> compliance{};  ///< the gait's compliances, joint order
};

struct JointCommandOutput {
    Eigen::VectorXd position_rad;
    Eigen::VectorXd velocity_rad_s;       ///< backward difference of position_rad
    Eigen::VectorXd acceleration_rad_s2;  ///< low-passed backward difference of velocity_rad_s
    std::array<double, 18> compliance{};
    double startup_blend = 0.0;  ///< progress of the start-up blend, >= 1 when done
};

class JointCommandFilter {
  public:
    /// `start_rad` and `start_compliance`: the power-on pose and compliances (18 joints, joint
    /// order), also the previous command of the first cycle (at rest). Throws
    /// std::invalid_argument for other sizes or a negative time.
    JointCommandFilter(const JointCommandParams& params, const Eigen::VectorXd& start_rad,
                       const std::array<double, 18>& start_compliance);

    const JointCommandOutput& step(const JointCommandInput& in);
    const JointCommandOutput& output() const { return out_; }

  private:
    JointCommandParams params_;
    JointPose start_pose_;
    std::array<double, 18> start_compliance_;
    Eigen::VectorXd q_prev_, qd_prev_;
    JointCommandOutput out_;
};

}  // namespace stride::gait
