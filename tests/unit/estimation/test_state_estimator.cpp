// The estimator behind state_estimator on the kid URDF: joint states by time stamp, the walking
// gate of the acceleration compensation, the kinematics wired to the attitude, calibration events
// reported once, and its params as one declaration each (readParams / paramTable).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "imu_sim.hpp"
#include "kid_model.hpp"
#include "stride/common/config.hpp"
#include "stride/common/params.hpp"
#include "stride/estimation/state_estimator.hpp"
#include "stride/model/robot_model.hpp"

namespace se = stride::estimation;
namespace sm = stride::model;
namespace st = stride::testing;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::VectorXd;

namespace {

using st::haltPose;
using st::idx;
using st::kid;

se::StateEstimatorRobot robot() {
    se::StateEstimatorRobot r;
    r.halt_q = haltPose();
    r.imu_position_m = Vector3d(0.0, 0.0, 0.1);
    return r;
}

// Every joint of the model, in model order.
se::JointStateSample joints(int64_t utime_us, const VectorXd& q) {
    se::JointStateSample j;
    j.utime_us = utime_us;
    for (int i = 0; i < q.size(); ++i) {
        j.index.push_back(i);
        j.position_rad.push_back(q[i]);
        j.velocity_rad_s.push_back(0.1 * i);
    }
    return j;
}

// One step of `ms` milliseconds of a still, upright robot (1 kHz IMU, 30 C).
se::StateEstimatorInput still(st::ImuSim& imu, int64_t& utime_us, int ms) {
    se::StateEstimatorInput in;
    for (int k = 0; k < ms; ++k) {
        utime_us += 1000;
        const auto s = imu.sample(Quaterniond::Identity(), Vector3d::Zero(), 1e-3);
        in.imu.push_back({utime_us, s.gyro, s.acc, 30.0});
    }
    in.now_us = utime_us;
    return in;
}

}  // namespace

TEST(StateEstimator, JointStatesAreAppliedByTimeStampNotByArrival) {
    se::StateEstimator est(kid(), {}, robot(), {});
    const VectorXd q0 = haltPose();
    VectorXd q1 = q0, q2 = q0;
    q1[idx("left_knee_pitch")] = 0.6;
    q2[idx("left_knee_pitch")] = 0.7;
    se::StateEstimatorInput in;
    in.now_us = 10000;
    EXPECT_FALSE(est.step(in).have_joints);  // nothing measured: no kinematics reported
    in.now_us = 20000;
    // Arrival order 19000 (q1), 20000 (q2, same instant as the step: not yet), 18000 (q0).
    in.joint_states = {joints(19000, q1), joints(20000, q2), joints(18000, q0)};
    const auto& a = est.step(in);
    ASSERT_TRUE(a.have_joints);
    EXPECT_EQ(a.q, q1);  // the newest stamped before the step, whatever arrived last
    EXPECT_DOUBLE_EQ(a.qd[3], 0.3);
    in.joint_states.clear();
    in.now_us = 30000;
    EXPECT_EQ(est.step(in).q, q2);  // kept for the next step
}

TEST(StateEstimator, UnknownAndMalformedJointEntriesAreIgnored) {
    se::StateEstimator est(kid(), {}, robot(), {});
    se::JointStateSample j;
    j.utime_us = 1000;
    j.index = {-1, 999, idx("right_knee_pitch"), idx("left_knee_pitch")};
    j.position_rad = {1.0, 2.0, 0.9};  // one short of index: the last entry has no value
    j.velocity_rad_s = {0.0, 0.0, 0.5, 0.0};
    se::StateEstimatorInput in;
    in.now_us = 2000;
    in.joint_states = {j};
    const auto& o = est.step(in);
    ASSERT_TRUE(o.have_joints);
    VectorXd expect = haltPose();
    expect[idx("right_knee_pitch")] = 0.9;
    EXPECT_EQ(o.q, expect);
    EXPECT_EQ(o.qd[idx("right_knee_pitch")], 0.5);
}

TEST(StateEstimator, AccelerationIsCompensatedOnlyWithinTheTimeoutOfAWalkingGaitState) {
    auto compensated = [](const se::StateEstimatorParams& p, bool walking) {
        se::StateEstimator est(kid(), p, robot(), {});
        st::ImuSim imu(st::ImuModel{}, 7);
        int64_t t = 0;
        std::vector<int> per_step;
        for (int k = 0; k < 5; ++k) {  // 5 steps of 100 ms
            auto in = still(imu, t, 100);
            in.joint_states = {joints(t - 1000, haltPose())};
            if (k == 1) in.gait_states = {{t - 50000, walking}};  // walking from 50 ms ago
            per_step.push_back(est.step(in).compensated_samples);
        }
        return per_step;
    };
    se::StateEstimatorParams p;  // only_while_walking, 0.2 s timeout
    // Step 1 (t = 100..200 ms, gait state at 150 ms): every sample, step 2 too (<= 350 ms); step
    // 3 (300..400 ms) up to 350 ms only.
    EXPECT_EQ(compensated(p, true), (std::vector<int>{0, 100, 100, 50, 0}));
    EXPECT_EQ(compensated(p, false), (std::vector<int>{0, 0, 0, 0, 0}));
    p.imu.acceleration_compensation.only_while_walking = false;
    EXPECT_EQ(compensated(p, false), (std::vector<int>{100, 100, 100, 100, 100}));
    p.imu.acceleration_compensation.filter.enabled = false;
    EXPECT_EQ(compensated(p, true), (std::vector<int>{0, 0, 0, 0, 0}));
}

TEST(StateEstimator, KinematicsUseTheJointStateAndTheEstimatedOrientation) {
    se::StateEstimatorParams p;
    se::StateEstimator est(kid(), p, robot(), {});
    st::ImuSim imu(st::ImuModel{}, 8);
    int64_t t = 0;
    VectorXd q = haltPose();  // left foot lifted: the right one supports
    q[idx("left_hip_pitch")] = -0.4;
    q[idx("left_knee_pitch")] = 0.8;
    q[idx("left_ankle_pitch")] = -0.4;
    const se::StateEstimatorOutput* o = nullptr;
    for (int k = 0; k < 20; ++k) {
        auto in = still(imu, t, 10);
        in.joint_states = {joints(t - 1000, q)};
        o = &est.step(in);
    }
    ASSERT_TRUE(o->have_joints);
    ASSERT_TRUE(o->have_stance);
    // The same kinematics run by hand on the estimator's orientation of this step.
    se::KinematicStateParams kp = p.kinematics;
    kp.sole_below_ankle_m = robot().sole_below_ankle_m;
    se::KinematicState ks(kid(), kp, haltPose());
    const auto& k = ks.update(0.0, q, o->orientation);
    EXPECT_LT((o->kinematics.com_pos_m - k.com_pos_m).norm(), 1e-12);
    EXPECT_EQ(o->kinematics.support_foot, stride::common::Side::kRight);
    EXPECT_EQ(k.support_foot, stride::common::Side::kRight);
    EXPECT_DOUBLE_EQ(o->omega0_rad_s, ks.omega0());
    EXPECT_NEAR(o->fused.fused_pitch, 0.0, 0.01);
    EXPECT_EQ(o->source_utime_us, t);

    p.stance_frame.enabled = false;
    se::StateEstimator no_stance(kid(), p, robot(), {});
    auto in = still(imu, t, 10);
    in.joint_states = {joints(t - 1000, q)};
    EXPECT_FALSE(no_stance.step(in).have_stance);
}

TEST(StateEstimator, AFinishedCalibrationIsReportedInExactlyOneStep) {
    se::StateEstimator est(kid(), {}, robot(), {});
    ASSERT_EQ(est.startCalibration(se::ImuCalibrationKind::kGyroBias, 3.0), "");
    st::ImuModel m;
    m.gyro_bias_rad_s = Vector3d(0.01, 0.0, 0.0);
    m.gyro_noise_density_rad_s_sqrt_hz = 1e-3;
    st::ImuSim imu(m, 9);
    int64_t t = 0;
    int steps_with_event = 0;
    bool running_seen = false;
    for (int k = 0; k < 200; ++k) {  // 4 s in steps of 20 ms
        const auto& o = est.step(still(imu, t, 20));
        running_seen |= o.calibration_running == se::ImuCalibrationKind::kGyroBias;
        if (!o.calibration_events.empty()) {
            ++steps_with_event;
            ASSERT_EQ(o.calibration_events.size(), 1u);
            EXPECT_TRUE(o.calibration_events[0].ok) << o.calibration_events[0].message;
            EXPECT_EQ(o.calibration_running, se::ImuCalibrationKind::kNone);
        }
    }
    EXPECT_TRUE(running_seen);
    EXPECT_EQ(steps_with_event, 1);
    EXPECT_LT((est.calibration().gyro_bias_rad_s - m.gyro_bias_rad_s).norm(), 3e-3);
    EXPECT_NE(est.startCalibration(se::ImuCalibrationKind::kOrientationOffset, 0.0), "");
}

TEST(StateEstimatorParams, ReadFromTheConfigSectionWithRangesAndListedOnce) {
    const auto c = stride::common::Config::fromString(
        "attitude: {kp_per_s: 3.0}\nbias_calibration: {enabled: false, nominal_rate_hz: 500}\n"
        "acceleration_compensation: {cutoff_hz: 15, only_while_walking: false}\n"
        "kinematics: {com_height_m: 0.3}\nstance_frame: {enabled: false}\n");
    const auto p = stride::common::readParams<se::StateEstimatorParams>(c);
    c.finish();
    EXPECT_EQ(p.imu.attitude.kp_per_s, 3.0);
    EXPECT_EQ(p.imu.attitude.ti_s, se::AttitudeEstimatorParams{}.ti_s);
    EXPECT_FALSE(p.imu.bias_calibration.enabled);
    EXPECT_EQ(p.imu.bias_calibration.detector.nominal_rate_hz, 500.0);
    EXPECT_EQ(p.imu.acceleration_compensation.filter.cutoff_hz, 15.0);
    EXPECT_FALSE(p.imu.acceleration_compensation.only_while_walking);
    EXPECT_EQ(p.kinematics.com_height_m, 0.3);
    EXPECT_FALSE(p.stance_frame.enabled);
    EXPECT_THROW(stride::common::readParams<se::StateEstimatorParams>(
                     stride::common::Config::fromString("attitude: {kp_per_s: 500}")),
                 stride::common::ConfigError);
    const auto bad = stride::common::Config::fromString("kinematics: {com_hieght_m: 0.3}");
    stride::common::readParams<se::StateEstimatorParams>(bad);
    EXPECT_THROW(bad.finish(), stride::common::ConfigError);  // a misspelt key stops start-up

    const auto table = stride::common::paramTable<se::StateEstimatorParams>();
    std::vector<std::string> names;
    for (const auto& row : table) {
        names.push_back(row.name);
        EXPECT_FALSE(row.doc.empty()) << row.name;
    }
    for (const char* n :
         {"attitude.acc_trust_band_m_s2", "baseline.time_constant_s",
          "bias_calibration.apply_after_averaged_s", "bias_calibration.nominal_rate_hz",
          "acceleration_compensation.enabled", "acceleration_compensation.gait_state_timeout_s",
          "kinematics.velocity_time_constant_s", "stance_frame.enabled"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    auto sorted = names;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a key twice";
}
