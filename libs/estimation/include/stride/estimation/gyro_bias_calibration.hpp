// Gyro bias auto-calibration (fused-angle paper §IV): "Brief intervals where the robot is at rest
// are automatically detected and used to converge the gyroscope bias estimate to the true measured
// value. This automatically provides a good initial estimate of the gyro bias, and is robust to
// sudden changes in sensor conditions."
//
// Rest detection: a sliding window (window_s) of gyro and accelerometer samples is "quiet" when
//   - every gyro axis and every accelerometer axis has a standard deviation below its threshold,
//   - the gyro means of the older and the newer half of the window differ by less than
//     max_gyro_mean_change_rad_s (catches slow, smooth motions the variance misses), and
//   - |gyro mean| <= max_bias_rad_s (a turn at constant rate has no variance; anything faster
//     than a plausible bias is motion. A constant turn slower than that is indistinguishable from
//     bias with these sensors).
// The robot is resting once windows have been quiet for min_rest_duration_s in a row.
// Bias update: a sample contributes only after it has left the window with every window that
// contained it quiet, so the onset of a motion (seen by the detector a few samples late) never
// reaches the estimate. Contributing samples are averaged with weight dt: a running mean of all
// rest time so far, which turns into a first-order low-pass of time constant averaging_time_s once
// that much rest time has been averaged (so the estimate keeps following slow drift). While
// moving, the accumulated weight decays with forget_time_s, so a bias learned long ago counts
// less against a new rest interval. Sudden changes: once a rest interval has averaged
// change_test_time_s, its mean is compared with the estimate it started from; if they differ by
// more than change_threshold_sigma standard deviations (from the noise seen at rest and both
// averaging times) on any axis, the old estimate is dropped and the interval mean replaces it.
// The calibrator works on whatever gyro it is fed (raw, or scaled and rotated to the trunk frame);
// its bias is in that same frame and scale.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace stride::estimation {

struct GyroBiasAutoCalibrationParams {
    double nominal_rate_hz = 1000.0;           ///< IMU rate; sets the window length in samples
    double window_s = 0.5;                     ///< rest detection window
    double min_rest_duration_s = 1.0;          ///< quiet windows in a row before "resting"
    double max_gyro_std_rad_s = 0.25;          ///< per axis, above the sensor noise
    double max_acc_std_m_s2 = 0.3;             ///< per axis (MEMS noise at 1 kHz is ~0.13)
    double max_gyro_mean_change_rad_s = 0.08;  ///< between the window halves, per axis
    double max_bias_rad_s = 0.2;               ///< |window gyro mean| above this is motion
    double averaging_time_s = 30.0;            ///< rest time averaged before low-passing
    double forget_time_s = 300.0;              ///< decay of the averaged weight while moving
    double change_test_time_s = 1.0;           ///< rest averaged before testing for a sudden change
    double change_threshold_sigma = 5.0;       ///< a larger difference is a sudden change

    // The keys of the state_estimator config section bias_calibration (common::readParams).
    // Defaults: the robots' 1 kHz IMU (the simulated one of config/robots/*/robot.yaml).
    template <class V>
    void describe(V& v) {
        v.param("nominal_rate_hz", nominal_rate_hz, {1.0, 1e5}, "Hz", "IMU sample rate");
        v.param("window_s", window_s, {0.01, 60.0}, "s", "rest detection window");
        v.param("max_gyro_std_rad_s", max_gyro_std_rad_s, {0.0, 10.0}, "rad/s",
                "rest: gyro standard deviation per axis below this");
        v.param("max_acc_std_m_s2", max_acc_std_m_s2, {0.0, 10.0}, "m/s^2",
                "rest: accelerometer standard deviation per axis below this");
        v.param("min_rest_duration_s", min_rest_duration_s, {0.0, 60.0}, "s",
                "quiet windows in a row before the robot counts as resting");
    }
};

/// Throws std::invalid_argument naming the field if a parameter is out of range.
void validate(const GyroBiasAutoCalibrationParams& p);

struct GyroBiasAutoCalibrationState {
    bool resting = false;
    Eigen::Vector3d bias_rad_s = Eigen::Vector3d::Zero();
    /// Averaged rest time / averaging_time_s in [0, 1]: 0 = nothing learnt yet.
    double confidence = 0.0;
    /// Approximate 1-sigma uncertainty of bias_rad_s per axis, from the gyro noise seen at rest
    /// and the averaged rest time (infinite before any rest).
    Eigen::Vector3d bias_std_rad_s =
        Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    double averaged_time_s = 0.0;        ///< effective weight of the estimate (s of rest data)
    double rest_duration_s = 0.0;        ///< length of the current quiet stretch, 0 when moving
    std::uint64_t rest_intervals = 0;    ///< number of rest intervals detected
    std::uint64_t bias_changes = 0;      ///< sudden bias changes detected (estimate replaced)
    std::uint64_t rejected_samples = 0;  ///< bad dt or non-finite values: ignored
};

class GyroBiasAutoCalibrator {
  public:
    /// Throws std::invalid_argument on bad params.
    explicit GyroBiasAutoCalibrator(
        const GyroBiasAutoCalibrationParams& params = {},
        const Eigen::Vector3d& initial_bias_rad_s = Eigen::Vector3d::Zero());

    /// Feeds one IMU sample taken dt_s after the previous one.
    const GyroBiasAutoCalibrationState& update(double dt_s, const Eigen::Vector3d& gyro_rad_s,
                                               const Eigen::Vector3d& acc_m_s2);
    const GyroBiasAutoCalibrationState& state() const { return state_; }
    const GyroBiasAutoCalibrationParams& params() const { return params_; }

    /// Clears everything; the bias restarts at `bias_rad_s` with zero confidence.
    void reset(const Eigen::Vector3d& bias_rad_s = Eigen::Vector3d::Zero());
    /// Keeps the bias value but drops its weight, so the next rest interval replaces it (e.g. on a
    /// calibration command, or after a known change of the sensor).
    void forget();

  private:
    struct Sample {
        Eigen::Vector3d gyro;
        Eigen::Vector3d acc;
        double dt;
    };
    void recomputeSums();
    bool windowQuiet();
    void commit(const Eigen::Vector3d& mean_gyro, double weight_s);

    GyroBiasAutoCalibrationParams params_;
    std::size_t n_ = 0;     // window length
    std::size_t half_ = 0;  // newer half length
    std::vector<Sample> buf_;
    std::size_t head_ = 0;   // next write position
    std::size_t count_ = 0;  // samples in the window
    std::size_t pushes_since_recompute_ = 0;
    // Window sums relative to reference values (no cancellation in the variances).
    Eigen::Vector3d g_ref_ = Eigen::Vector3d::Zero(), a_ref_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d g_sum_ = Eigen::Vector3d::Zero(), g_sq_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d a_sum_ = Eigen::Vector3d::Zero(), a_sq_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d g_new_sum_ = Eigen::Vector3d::Zero();  // newest half_ samples
    Eigen::Vector3d window_gyro_var_ = Eigen::Vector3d::Zero();
    std::size_t quiet_count_ = 0;  // consecutive quiet windows
    double quiet_time_s_ = 0.0;
    // Samples that left the window during a quiet stretch not yet long enough to count as rest.
    Eigen::Vector3d candidate_sum_ = Eigen::Vector3d::Zero();
    double candidate_w_ = 0.0;
    Eigen::Vector3d noise_var_ = Eigen::Vector3d::Zero();  // gyro variance seen at rest
    // Current rest interval alone, and the estimate it started from (sudden change test).
    Eigen::Vector3d interval_sum_ = Eigen::Vector3d::Zero();
    double interval_w_ = 0.0;
    Eigen::Vector3d prior_bias_ = Eigen::Vector3d::Zero();
    double prior_w_ = 0.0;
    GyroBiasAutoCalibrationState state_;
};

}  // namespace stride::estimation
