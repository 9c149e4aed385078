#include "stride/planning/support_odometry.hpp"

#include <Eigen/Geometry>

#include "stride/planning/steering.hpp"

namespace stride::planning {

void SupportOdometry::reset(const Eigen::Vector2d& com_world_m) {
    started_ = false;
    had_sample_ = false;
    last_increment_m_.setZero();
    start_com_m_ = com_world_m;
    out_ = SupportOdometryOutput{};
}

const SupportOdometryOutput& SupportOdometry::step(const SupportOdometryInput& in) {
    const Eigen::Vector2d com = Eigen::Rotation2Dd(in.yaw_rad) * in.com_local_m;
    out_.switched = false;
    const std::size_t s = common::index(in.support);
    if (!started_) {
        started_ = true;
        support_ = in.support;
        out_.foot_yaw_rad[common::index(common::opposite(in.support))] = in.support_foot_yaw_rad;
        out_.support_world_m = start_com_m_ - com;
        previous_support_m_ = out_.support_world_m;
    } else if (in.support != support_) {
        // The CoM did not jump at the change: place the new foot under the last CoM position
        // carried one sample on by its last increment (the CoM moves ~1 mm per 5 ms sample; not
        // carried, that error would add up over the steps).
        previous_support_m_ = out_.support_world_m;
        out_.support_world_m = last_com_world_m_ + last_increment_m_ - com;
        support_ = in.support;
        out_.switched = true;
        ++out_.switches;
    }
    // The old support foot keeps its yaw of the last sample it stood on (set below, then).
    out_.foot_yaw_rad[s] = in.support_foot_yaw_rad;
    out_.walking_direction_rad =
        walkingDirection(out_.foot_yaw_rad[common::index(common::Side::kLeft)],
                         out_.foot_yaw_rad[common::index(common::Side::kRight)]);
    out_.com_world_m = out_.support_world_m + com;
    last_increment_m_ = out_.switched || !had_sample_
                            ? Eigen::Vector2d::Zero().eval()
                            : (out_.com_world_m - last_com_world_m_).eval();
    had_sample_ = true;
    last_com_world_m_ = out_.com_world_m;
    out_.feet_midpoint_m = out_.switches > 0 ? 0.5 * (out_.support_world_m + previous_support_m_)
                                             : out_.support_world_m;
    return out_;
}

}  // namespace stride::planning
