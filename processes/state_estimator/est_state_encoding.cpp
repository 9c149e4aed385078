#include "est_state_encoding.hpp"

#include "stride/common/side.hpp"
#include "stride/node/wire_vectors.hpp"

namespace stride::processes {
namespace {

using node::put3;
using node::putQ;

void putFused(const math::FusedAngles& f, est_state_t& m) {
    m.fused_yaw_rad = f.fused_yaw;
    m.fused_pitch_rad = f.fused_pitch;
    m.fused_roll_rad = f.fused_roll;
    m.fused_hemi = f.hemi;
}

}  // namespace

void encodeEstState(const estimation::StateEstimatorOutput& out,
                    const std::vector<std::string>& joint_names, est_state_t& m) {
    m.utime = out.utime_us;
    m.source_utime = out.source_utime_us;
    putQ(out.orientation, m.quat_wxyz);
    putFused(out.fused, m);
    put3(out.angular_velocity_rad_s, m.angular_velocity_rad_s);
    put3(out.gyro_bias_rad_s, m.gyro_bias_rad_s);
    if (out.have_joints) {
        const auto& k = out.kinematics;
        put3(k.com_pos_m, m.com_pos_m);
        put3(k.com_vel_m_s, m.com_vel_m_s);
        put3(k.dcm_m, m.dcm_m);
        m.trunk_height_m = k.trunk_height_m;
        m.support_foot = common::toWire(k.support_foot);
        m.contact_left = k.contact_left;
        m.contact_right = k.contact_right;
        m.num_joints = static_cast<int32_t>(joint_names.size());
        m.joint_name = joint_names;
        m.joint_pos_rad.assign(out.q.data(), out.q.data() + out.q.size());
        m.joint_vel_rad_s.assign(out.qd.data(), out.qd.data() + out.qd.size());
    }
    if (out.have_stance) {
        const auto& sf = out.stance;
        put3(sf.stance_pos_odom_m, m.stance_foot_pos_m);
        putQ(sf.stance_quat_odom, m.stance_foot_quat_wxyz);
        put3(sf.base_pos_stance_m, m.base_pos_stance_m);
        putQ(sf.base_quat_stance, m.base_quat_stance_wxyz);
        put3(sf.base_vel_stance_m_s, m.base_vel_stance_m_s);
        put3(sf.base_ang_vel_stance_rad_s, m.base_ang_vel_stance_rad_s);
        m.theta_rad = sf.theta_rad;
        m.theta_rate_rad_s = sf.theta_rate_rad_s;
        m.support_switches = sf.support_switches;
    }
    m.omega0_rad_s = out.omega0_rad_s;
    m.estimator_converged = out.converged;
    m.calibration_state = static_cast<int8_t>(out.calibration_running);
}

void encodeBaseline(const estimation::StateEstimatorOutput& out, est_state_t& m) {
    putQ(out.baseline_orientation, m.quat_wxyz);
    putFused(out.baseline_fused, m);
    put3(out.baseline_gyro_bias_rad_s, m.gyro_bias_rad_s);
}

}  // namespace stride::processes
