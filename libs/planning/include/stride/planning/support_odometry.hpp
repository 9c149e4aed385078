// Planar odometry over the support feet from the state estimator's outputs: EST_STATE gives the
// CoM relative to the support foot (yaw-aligned with the trunk) and the trunk yaw. At a support
// change the CoM is the same point seen from both feet, so the new support foot lies at
//   p_new = p_old + R(yaw) (c_old − c_new)
// (c_old the last CoM before the change, c_new the first after). The steering paper's Poincaré
// section state (the midpoint of the two feet, eq. 53–54) is then the mean of the two.
// The walking direction q0 = (q_l + q_r)/2 of eq. (39) is the circular mean of the two feet's
// yaws: the stance foot's now (EST_STATE's stance foot orientation) and the other foot's as it was
// when it left the ground (its last sample as the stance foot). The trunk yaw differs from it by
// the legs' hip yaws.
#pragma once

#include <Eigen/Core>

#include "stride/planning/nominal_step.hpp"

namespace stride::planning {

struct SupportOdometryInput {
    double yaw_rad = 0.0;  ///< trunk yaw, world
    common::Side support = common::Side::kLeft;
    Eigen::Vector2d com_local_m = Eigen::Vector2d::Zero();  ///< CoM − support foot, yaw frame
    double support_foot_yaw_rad = 0.0;                      ///< yaw of the support foot, world
};

struct SupportOdometryOutput {
    bool switched = false;  ///< this sample changed the support foot
    int switches = 0;       ///< support changes since reset()
    Eigen::Vector2d support_world_m = Eigen::Vector2d::Zero();
    Eigen::Vector2d feet_midpoint_m = Eigen::Vector2d::Zero();  ///< of the last two supports
    Eigen::Vector2d com_world_m = Eigen::Vector2d::Zero();
    /// Yaw of each foot (common::index order): the support foot's now, the other's at its liftoff
    /// (before the first switch: the support foot's, both feet taken as parallel).
    double foot_yaw_rad[2] = {0.0, 0.0};
    double walking_direction_rad = 0.0;  ///< q0 of eq. (39) from foot_yaw_rad
};

class SupportOdometry {
  public:
    /// The next sample's support foot is placed so that its CoM lies at com_world_m.
    void reset(const Eigen::Vector2d& com_world_m = Eigen::Vector2d::Zero());
    const SupportOdometryOutput& step(const SupportOdometryInput& in);
    const SupportOdometryOutput& output() const { return out_; }

  private:
    bool started_ = false;
    Eigen::Vector2d start_com_m_ = Eigen::Vector2d::Zero();
    common::Side support_ = common::Side::kLeft;
    Eigen::Vector2d last_com_world_m_ = Eigen::Vector2d::Zero();
    Eigen::Vector2d last_increment_m_ = Eigen::Vector2d::Zero();  ///< CoM motion, last sample
    bool had_sample_ = false;
    Eigen::Vector2d previous_support_m_ = Eigen::Vector2d::Zero();
    SupportOdometryOutput out_;
};

}  // namespace stride::planning
