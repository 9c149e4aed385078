// Kinematic acceleration compensation of the accelerometer while walking.
//
// The attitude filter reads the accelerometer as "up" (specific force f = R^T (a + g z)). While
// walking the trunk sways and bobs at the step frequency: ~1 m/s^2 of linear acceleration tilts
// that reading by several degrees, and the filter (Kp = 2.2 /s, a 0.35 Hz corner) passes a third of
// the 1 Hz part: 2-5 deg of fused pitch and roll error and, through the 0.4 m lever of the trunk,
// 20-40 mm of CoM error (measured in the simulator).
//
// With the support sole fixed on the ground, the IMU's linear acceleration is the second derivative
// of p = R_g (p_imu - s), the IMU relative to the support sole s (both trunk coordinates from the
// leg kinematics) rotated by a gyro-only attitude R_g (integrated bias-corrected rates, never
// corrected by the accelerometer). Why R_g:
//  - the estimated orientation cannot be used: its error d enters p as 0.4 m x d, comes back as
//    0.4 d''/g of measured tilt and closes a positive feedback loop (unstable at ~12 /s);
//  - the support-foot frame cannot be used either: the stance foot of a walking robot rocks on its
//    edges by several degrees, which the 0.4 m lever turns into m/s^2 of spurious acceleration;
//  - a constant error E of R_g cancels: R_g^T (E R a) = R^T a. Only its drift rate enters.
// p is passed through two cascaded second-order state-variable filters (natural frequency
// w_c = 2 pi cutoff_hz, damping zeta each):
//   stage k: a_k = w_c^2 (u_k - x_k) - 2 zeta w_c v_k,  v_k += a_k dt,  x_k += v_k dt,
//   u_1 = p, u_2 = x_1, a = a_2.
// One stage alone would give p'' through s^2 w_c^2 / (s^2 + 2 zeta w_c s + w_c^2), whose gain tends
// to w_c^2 at high frequency: encoder quantization (1.5 mrad x 0.4 m) would come out as m/s^2
// spikes. The cascade rolls off as w_c^4 / s^2 instead, at twice the delay (2 x 2 zeta / w_c).
// A support switch moves the reference point: the positions shift by R_g (s_old - s_new), taken at
// the same instant, so velocity and acceleration run on without a jump. The compensated reading is
//   f' = f - R_g^T a  (trunk frame),
// with |a| clamped to max_accel_m_s2 (a slipping foot or a fall breaks the fixed-sole premise).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace stride::estimation {

struct KinematicAccelerationParams {
    bool enabled = true;
    double cutoff_hz = 20.0;      ///< w_c / 2 pi: above the 1-2 Hz gait, below encoder noise
    double damping = 0.7071;      ///< zeta (Butterworth)
    double max_accel_m_s2 = 6.0;  ///< clamp on |a|
    double max_dt_s = 0.05;       ///< longer gaps restart the filter at rest
    Eigen::Vector3d imu_position_m = Eigen::Vector3d::Zero();  ///< IMU origin, trunk frame

    // The keys of the state_estimator config section acceleration_compensation
    // (common::readParams; imu_position_m comes from robot.yaml).
    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled, "remove the kinematic acceleration from the accelerometer");
        v.param("cutoff_hz", cutoff_hz, {0.1, 100.0}, "Hz",
                "w_c / 2 pi of the two state-variable filters: gait 1-2 Hz passes");
        v.param("damping", damping, {0.1, 5.0}, "", "zeta of each filter stage");
        v.param("max_accel_m_s2", max_accel_m_s2, {0.0, 50.0}, "m/s^2",
                "clamp on the compensated acceleration (a slipping foot, a fall)");
    }
};

/// Throws std::invalid_argument naming the field if a parameter is out of range.
void validate(const KinematicAccelerationParams& p);

class KinematicAcceleration {
  public:
    explicit KinematicAcceleration(const KinematicAccelerationParams& params = {});

    /// Integrates the gyro-only attitude R_g with a bias-corrected trunk rate (every IMU sample).
    void propagate(double dt_s, const Eigen::Vector3d& trunk_rate_rad_s);

    /// One filter step, dt_s after the previous one: both sole points in trunk coordinates
    /// ([0] left, [1] right) and the support foot (0 / 1). Returns the IMU's linear acceleration
    /// in trunk coordinates (zero when disabled or restarting).
    const Eigen::Vector3d& update(double dt_s, const Eigen::Vector3d (&sole_in_trunk_m)[2],
                                  int support_foot);

    /// Specific force (trunk frame) with the kinematic acceleration removed.
    Eigen::Vector3d compensate(const Eigen::Vector3d& acc_trunk_m_s2) const {
        return acc_trunk_m_s2 - accel_trunk_;
    }

    /// The IMU's acceleration in trunk coordinates.
    const Eigen::Vector3d& accelerationTrunk() const { return accel_trunk_; }
    const Eigen::Quaterniond& gyroAttitude() const { return attitude_; }
    void reset();
    const KinematicAccelerationParams& params() const { return params_; }

  private:
    KinematicAccelerationParams params_;
    Eigen::Quaterniond attitude_ = Eigen::Quaterniond::Identity();  // R_g, world' <- trunk
    bool have_state_ = false;
    int support_foot_ = -1;
    // Filter states (position, velocity) of the two stages, R_g coordinates.
    Eigen::Vector3d x_[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    Eigen::Vector3d v_[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    Eigen::Vector3d accel_trunk_ = Eigen::Vector3d::Zero();
};

}  // namespace stride::estimation
