// The shared validators of node/message_checks.hpp: a valid message passes; every checked field
// set to NaN/inf is "nan"; a side other than SIDE_LEFT/SIDE_RIGHT (every other int8) and every
// bound just outside its range are "range", the bound itself passes.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "stride/node/message_checks.hpp"

using namespace stride;
using stride::node::checkEstState;
using stride::node::checkEstStateJoints;
using stride::node::checkGaitState;
using stride::node::checkStepPlan;
using stride::node::checkWalkCmd;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Every entry of the array `field` set to NaN or +-inf: refused as "nan".
template <class M, class Check>
void expectEachNonFiniteEntryRefused(const M& valid, std::vector<double> M::*field, Check check) {
    for (const double bad : {kNan, kInf, -kInf}) {
        for (std::size_t j = 0; j < (valid.*field).size(); ++j) {
            M m = valid;
            (m.*field)[j] = bad;
            EXPECT_EQ(check(m), "nan") << j << " " << bad;
        }
    }
}

est_state_t validEst() {
    est_state_t m{};
    m.quat_wxyz[0] = 1.0;
    m.com_pos_m[2] = 0.3;
    m.dcm_m[2] = 0.3;
    m.omega0_rad_s = std::sqrt(9.81 / 0.3);
    m.support_foot = est_state_t::SIDE_RIGHT;
    return m;
}

gait_state_t validGait() {
    gait_state_t m{};
    m.phase_rad = 1.0;
    m.gait_frequency_hz = 2.0;
    m.support_foot = gait_state_t::SIDE_LEFT;
    return m;
}

step_plan_t validPlan() {
    step_plan_t m{};
    m.valid = true;
    m.step_duration_s = 0.25;
    m.nominal_step_duration_s = 0.25;
    m.time_to_touchdown_s = 0.1;
    m.landing_pos_m[1] = 0.1;
    m.support_foot = step_plan_t::SIDE_RIGHT;
    return m;
}

walk_cmd_t validWalk() {
    walk_cmd_t m{};
    m.walk = true;
    m.vx_m_s = 0.2;
    return m;
}

// Every int8 but the two sides.
template <class M>
void expectOnlyTheTwoSidesPass(M m, const std::function<std::string(const M&)>& check) {
    for (int v = -128; v <= 127; ++v) {
        m.support_foot = static_cast<int8_t>(v);
        EXPECT_EQ(check(m), v == 0 || v == 1 ? "" : "range") << "support_foot " << v;
    }
}

// Each field pointer set to NaN and to +inf is "nan".
template <class M>
void expectNonFiniteIsNan(const M& valid, const std::function<std::string(const M&)>& check,
                          const std::vector<std::function<double&(M&)>>& fields) {
    for (std::size_t i = 0; i < fields.size(); ++i) {
        for (const double bad : {kNan, kInf, -kInf}) {
            M m = valid;
            fields[i](m) = bad;
            EXPECT_EQ(check(m), "nan") << "field " << i << " = " << bad;
        }
    }
}

}  // namespace

TEST(MessageChecks, EstStateRefusesABadSideNonFiniteStateAndOmegaOutOfRange) {
    ASSERT_EQ(checkEstState(validEst()), "");
    expectOnlyTheTwoSidesPass<est_state_t>(validEst(), checkEstState);
    using F = std::function<double&(est_state_t&)>;
    std::vector<F> fields;
    for (int k = 0; k < 4; ++k)
        fields.push_back([k](est_state_t& m) -> double& { return m.quat_wxyz[k]; });
    for (int k = 0; k < 3; ++k) {
        fields.push_back([k](est_state_t& m) -> double& { return m.com_pos_m[k]; });
        fields.push_back([k](est_state_t& m) -> double& { return m.com_vel_m_s[k]; });
        fields.push_back([k](est_state_t& m) -> double& { return m.dcm_m[k]; });
    }
    fields.push_back([](est_state_t& m) -> double& { return m.omega0_rad_s; });
    fields.push_back([](est_state_t& m) -> double& { return m.fused_yaw_rad; });
    fields.push_back([](est_state_t& m) -> double& { return m.fused_pitch_rad; });
    fields.push_back([](est_state_t& m) -> double& { return m.fused_roll_rad; });
    expectNonFiniteIsNan<est_state_t>(validEst(), checkEstState, fields);
    for (const auto& [omega0, why] : std::vector<std::pair<double, std::string>>{
             {-1e-9, "range"}, {0.0, ""}, {100.0, ""}, {100.0 + 1e-9, "range"}, {1e6, "range"}}) {
        auto m = validEst();
        m.omega0_rad_s = omega0;
        EXPECT_EQ(checkEstState(m), why) << "omega0 " << omega0;
    }
}

// The joint-space controllers' EST_STATE check: everything the shared check refuses, and the
// joints: non-finite positions or velocities, a joint count other than the robot's (0 = no joint
// state yet passes, the caller skips it), fewer velocities than positions.
TEST(MessageChecks, EstStateJointsAddsFiniteJointsOfTheRobotsCountToTheSharedCheck) {
    auto valid = validEst();
    valid.num_joints = 3;
    valid.joint_pos_rad = {0.1, -0.2, 0.3};
    valid.joint_vel_rad_s = {0.0, 1.0, -1.0};
    ASSERT_EQ(checkEstStateJoints(valid, 3), "");
    expectOnlyTheTwoSidesPass<est_state_t>(
        valid, [](const est_state_t& m) { return checkEstStateJoints(m, 3); });
    auto shared = valid;
    shared.omega0_rad_s = -1.0;
    EXPECT_EQ(checkEstStateJoints(shared, 3), checkEstState(shared));
    using F = std::function<double&(est_state_t&)>;
    std::vector<F> fields;
    for (std::size_t k = 0; k < 3; ++k) {
        fields.push_back([k](est_state_t& m) -> double& { return m.joint_pos_rad[k]; });
        fields.push_back([k](est_state_t& m) -> double& { return m.joint_vel_rad_s[k]; });
    }
    expectNonFiniteIsNan<est_state_t>(
        valid, [](const est_state_t& m) { return checkEstStateJoints(m, 3); }, fields);
    EXPECT_EQ(checkEstStateJoints(valid, 14), "size");
    auto none = valid;
    none.num_joints = 0;
    none.joint_pos_rad.clear();
    none.joint_vel_rad_s.clear();
    EXPECT_EQ(checkEstStateJoints(none, 14), "");
    auto short_vel = valid;
    short_vel.joint_vel_rad_s.pop_back();
    EXPECT_EQ(checkEstStateJoints(short_vel, 3), "size");
}

TEST(MessageChecks, GaitStateRefusesABadSideNonFinitePhaseAndAPhaseBeyondPi) {
    ASSERT_EQ(checkGaitState(validGait()), "");
    expectOnlyTheTwoSidesPass<gait_state_t>(validGait(), checkGaitState);
    expectNonFiniteIsNan<gait_state_t>(
        validGait(), checkGaitState,
        {[](gait_state_t& m) -> double& { return m.phase_rad; },
         [](gait_state_t& m) -> double& { return m.gait_frequency_hz; }});
    const double pi = std::numbers::pi;
    for (const auto& [phase, why] :
         std::vector<std::pair<double, std::string>>{{-pi - 1e-3, "range"},
                                                     {-pi, ""},
                                                     {0.0, ""},
                                                     {pi, ""},
                                                     {pi + 1e-3, "range"},
                                                     {7.0, "range"}}) {
        auto m = validGait();
        m.phase_rad = phase;
        EXPECT_EQ(checkGaitState(m), why) << "phase " << phase;
    }
}

TEST(MessageChecks, StepPlanRefusesABadSideNonFiniteTimingAndAYawBeyondAHalfTurn) {
    ASSERT_EQ(checkStepPlan(validPlan()), "");
    expectOnlyTheTwoSidesPass<step_plan_t>(validPlan(), checkStepPlan);
    using F = std::function<double&(step_plan_t&)>;
    std::vector<F> fields = {[](step_plan_t& m) -> double& { return m.step_duration_s; },
                             [](step_plan_t& m) -> double& { return m.time_to_touchdown_s; },
                             [](step_plan_t& m) -> double& { return m.landing_yaw_rad; },
                             [](step_plan_t& m) -> double& { return m.nominal_step_duration_s; }};
    for (int k = 0; k < 2; ++k) {
        fields.push_back([k](step_plan_t& m) -> double& { return m.landing_pos_m[k]; });
        fields.push_back([k](step_plan_t& m) -> double& { return m.dcm_offset_m[k]; });
    }
    expectNonFiniteIsNan<step_plan_t>(validPlan(), checkStepPlan, fields);
    for (const auto& [yaw, why] : std::vector<std::pair<double, std::string>>{
             {-3.21, "range"}, {-3.2, ""}, {3.2, ""}, {3.21, "range"}}) {
        auto m = validPlan();
        m.landing_yaw_rad = yaw;
        EXPECT_EQ(checkStepPlan(m), why) << "yaw " << yaw;
    }
}

TEST(MessageChecks, WalkCmdRefusesNonFiniteAndVelocitiesBeyondTheirBounds) {
    ASSERT_EQ(checkWalkCmd(validWalk()), "");
    expectNonFiniteIsNan<walk_cmd_t>(validWalk(), checkWalkCmd,
                                     {[](walk_cmd_t& m) -> double& { return m.vx_m_s; },
                                      [](walk_cmd_t& m) -> double& { return m.vy_m_s; },
                                      [](walk_cmd_t& m) -> double& { return m.wz_rad_s; }});
    // Each velocity at its bound passes, just beyond it is refused, in both directions.
    const std::vector<std::pair<std::function<double&(walk_cmd_t&)>, double>> bounds = {
        {[](walk_cmd_t& m) -> double& { return m.vx_m_s; }, 2.0},
        {[](walk_cmd_t& m) -> double& { return m.vy_m_s; }, 2.0},
        {[](walk_cmd_t& m) -> double& { return m.wz_rad_s; }, 5.0}};
    for (std::size_t i = 0; i < bounds.size(); ++i) {
        for (const double sign : {-1.0, 1.0}) {
            for (const auto& [scale, why] :
                 std::vector<std::pair<double, std::string>>{{1.0, ""}, {1.0 + 1e-9, "range"}}) {
                auto m = validWalk();
                bounds[i].first(m) = sign * scale * bounds[i].second;
                EXPECT_EQ(checkWalkCmd(m), why) << "field " << i << " " << sign * scale;
            }
        }
    }
}

TEST(MessageChecks, ImuRefusesNonFiniteAndAGyroBeyondFullScale) {
    imu_t valid{};
    valid.accel_m_s2[2] = 9.81;
    valid.temperature_c = 35.0;
    ASSERT_EQ(node::checkImu(valid), "");
    using F = std::function<double&(imu_t&)>;
    std::vector<F> fields = {[](imu_t& m) -> double& { return m.temperature_c; }};
    for (int k = 0; k < 3; ++k) {
        fields.push_back([k](imu_t& m) -> double& { return m.gyro_rad_s[k]; });
        fields.push_back([k](imu_t& m) -> double& { return m.accel_m_s2[k]; });
    }
    expectNonFiniteIsNan<imu_t>(valid, node::checkImu, fields);
    for (int k = 0; k < 3; ++k) {
        for (const auto& [g, why] : std::vector<std::pair<double, std::string>>{
                 {-50.001, "range"}, {-50.0, ""}, {50.0, ""}, {50.001, "range"}}) {
            imu_t m = valid;
            m.gyro_rad_s[k] = g;
            EXPECT_EQ(node::checkImu(m), why) << "axis " << k << " " << g;
        }
    }
}

TEST(MessageChecks, JointStateRefusesANameCountOtherThanNumJointsAndNonFiniteValues) {
    joint_state_t valid{};
    valid.num_joints = 2;
    valid.name = {"a", "b"};
    valid.position_rad = {0.1, 0.2};
    valid.velocity_rad_s = {0.0, 0.0};
    valid.torque_nm = {0.0, 0.0};
    valid.command_torque_nm = {0.0, 0.0};
    valid.torque_saturated = {false, false};
    ASSERT_EQ(node::checkJointState(valid), "");
    for (const int n : {-1, 0, 1, 3}) {
        joint_state_t m = valid;
        m.num_joints = n;
        EXPECT_EQ(node::checkJointState(m), "size") << n;
    }
    for (const auto f : {&joint_state_t::position_rad, &joint_state_t::velocity_rad_s})
        expectEachNonFiniteEntryRefused(valid, f, node::checkJointState);
}

TEST(MessageChecks, CalibCmdRefusesAnUnknownKindADurationOutOfRangeAndNonFinite) {
    calib_cmd_t valid{};
    valid.kind = calib_cmd_t::GYRO_BIAS;
    valid.duration_s = 5.0;
    ASSERT_EQ(node::checkCalibCmd(valid), "");
    for (int k = -128; k <= 127; ++k) {
        calib_cmd_t m = valid;
        m.kind = static_cast<int8_t>(k);
        const bool known = k >= calib_cmd_t::GYRO_SCALE_LOW && k <= calib_cmd_t::GYRO_BIAS;
        EXPECT_EQ(node::checkCalibCmd(m), known ? "" : "kind") << k;
    }
    for (const auto& [d, why] : std::vector<std::pair<double, std::string>>{{-1.0, "range"},
                                                                            {0.0, "range"},
                                                                            {1e-3, ""},
                                                                            {600.0, ""},
                                                                            {600.001, "range"},
                                                                            {kNan, "range"},
                                                                            {kInf, "range"}}) {
        calib_cmd_t m = valid;
        m.duration_s = d;
        EXPECT_EQ(node::checkCalibCmd(m), why) << "duration " << d;
    }
    calib_cmd_t m = valid;
    m.reference_angle_rad = kNan;
    EXPECT_EQ(node::checkCalibCmd(m), "nan");
}

TEST(MessageChecks, ServoCmdRefusesNonFiniteAGainOutOfRangeAnUnknownModeAndNegativeDamping) {
    servo_cmd_t valid{};
    valid.num_joints = 2;
    valid.name = {"a", "b"};
    valid.position_rad = {0.1, -0.2};
    valid.p_gain = {32.0, 0.0};
    valid.torque_nm = {0.0, 1.0};
    valid.damping_nm_s_rad = {0.0, 5.0};
    valid.mode = {servo_cmd_t::MODE_POSITION, servo_cmd_t::MODE_DAMPING};
    ASSERT_EQ(node::checkServoCmd(valid), "");
    using F = std::function<double&(servo_cmd_t&)>;
    std::vector<F> fields;
    for (std::size_t k = 0; k < 2; ++k) {
        fields.push_back([k](servo_cmd_t& m) -> double& { return m.position_rad[k]; });
        fields.push_back([k](servo_cmd_t& m) -> double& { return m.p_gain[k]; });
        fields.push_back([k](servo_cmd_t& m) -> double& { return m.torque_nm[k]; });
        fields.push_back([k](servo_cmd_t& m) -> double& { return m.damping_nm_s_rad[k]; });
    }
    expectNonFiniteIsNan<servo_cmd_t>(valid, node::checkServoCmd, fields);
    for (const auto& [g, why] : std::vector<std::pair<double, std::string>>{
             {-1e-9, "range"}, {0.0, ""}, {254.0, ""}, {254.0 + 1e-9, "range"}}) {
        servo_cmd_t m = valid;
        m.p_gain[1] = g;
        EXPECT_EQ(node::checkServoCmd(m), why) << "p_gain " << g;
    }
    for (int v = -128; v <= 127; ++v) {
        servo_cmd_t m = valid;
        m.mode[0] = static_cast<int8_t>(v);
        const bool known = v >= servo_cmd_t::MODE_POSITION && v <= servo_cmd_t::MODE_DAMPING;
        EXPECT_EQ(node::checkServoCmd(m), known ? "" : "mode") << "mode " << v;
    }
    servo_cmd_t m = valid;
    m.damping_nm_s_rad[0] = -1e-9;
    EXPECT_EQ(node::checkServoCmd(m), "range");
}

TEST(MessageChecks, SimControlRefusesNonFiniteADurationOutOfRangeAndAnUnknownGround) {
    sim_control_t valid{};
    valid.command = sim_control_t::PUSH;
    valid.duration_s = 0.1;
    ASSERT_EQ(node::checkSimControl(valid), "");
    using F = std::function<double&(sim_control_t&)>;
    std::vector<F> fields;
    for (int k = 0; k < 3; ++k) {
        fields.push_back([k](sim_control_t& m) -> double& { return m.force_n[k]; });
        fields.push_back([k](sim_control_t& m) -> double& { return m.point_m[k]; });
        fields.push_back([k](sim_control_t& m) -> double& { return m.gyro_bias_rad_s[k]; });
        fields.push_back([k](sim_control_t& m) -> double& { return m.gyro_scale[k]; });
        fields.push_back([k](sim_control_t& m) -> double& { return m.hold_pos_m[k]; });
        fields.push_back([k](sim_control_t& m) -> double& { return m.hold_rpy_rad[k]; });
    }
    fields.push_back([](sim_control_t& m) -> double& { return m.duration_s; });
    fields.push_back([](sim_control_t& m) -> double& { return m.step_height_m; });
    fields.push_back([](sim_control_t& m) -> double& { return m.step_x_m; });
    fields.push_back([](sim_control_t& m) -> double& { return m.slope_rad; });
    fields.push_back([](sim_control_t& m) -> double& { return m.temperature_c; });
    expectNonFiniteIsNan<sim_control_t>(valid, node::checkSimControl, fields);
    for (const auto& [d, why] : std::vector<std::pair<double, std::string>>{
             {-1e-9, "range"}, {0.0, ""}, {60.0, ""}, {60.0 + 1e-9, "range"}}) {
        sim_control_t m = valid;
        m.duration_s = d;
        EXPECT_EQ(node::checkSimControl(m), why) << "duration " << d;
    }
    for (int v = -128; v <= 127; ++v) {
        sim_control_t m = valid;
        m.ground_model = static_cast<int8_t>(v);
        EXPECT_EQ(node::checkSimControl(m), "") << "not a GROUND command: ground_model unread";
        m.command = sim_control_t::GROUND;
        const bool known = v == sim_control_t::GROUND_RIGID || v == sim_control_t::GROUND_SOFT;
        EXPECT_EQ(node::checkSimControl(m), known ? "" : "range") << "ground_model " << v;
    }
}

TEST(MessageChecks, JointCmdRefusesNonFiniteSetpointsAndAModeNoControllerMayCommand) {
    joint_cmd_t valid{};
    valid.num_joints = 2;
    valid.name = {"a", "b"};
    valid.position_rad = {0.1, 0.2};
    valid.velocity_rad_s = valid.acceleration_rad_s2 = valid.feedforward_torque_nm = {0.0, 0.0};
    valid.compliance = {0.5, 0.5};
    valid.stiffness_nm_rad = valid.damping_nm_s_rad = {0.0, 0.0};
    ASSERT_EQ(node::checkJointCmd(valid), "");
    for (const auto f :
         {&joint_cmd_t::position_rad, &joint_cmd_t::velocity_rad_s,
          &joint_cmd_t::acceleration_rad_s2, &joint_cmd_t::feedforward_torque_nm,
          &joint_cmd_t::compliance, &joint_cmd_t::stiffness_nm_rad, &joint_cmd_t::damping_nm_s_rad})
        expectEachNonFiniteEntryRefused(valid, f, node::checkJointCmd);
    for (int k = -128; k <= 127; ++k) {
        joint_cmd_t m = valid;
        m.mode = static_cast<int8_t>(k);
        const bool known = k == joint_cmd_t::MODE_POSITION || k == joint_cmd_t::MODE_TORQUE;
        EXPECT_EQ(node::checkJointCmd(m), known ? "" : "mode") << k;
    }
}

TEST(MessageChecks, ServoStateRefusesNonFinitePositionsVelocitiesAndVoltage) {
    servo_state_t valid{};
    valid.num_joints = 2;
    valid.name = {"a", "b"};
    valid.position_rad = {0.1, 0.2};
    valid.velocity_rad_s = valid.torque_nm = valid.temperature_c = {0.0, 0.0};
    valid.battery_voltage_v = 15.0;
    ASSERT_EQ(node::checkServoState(valid), "");
    for (const auto f : {&servo_state_t::position_rad, &servo_state_t::velocity_rad_s})
        expectEachNonFiniteEntryRefused(valid, f, node::checkServoState);
    for (const double bad : {kNan, kInf, -kInf}) {
        servo_state_t b = valid;
        b.battery_voltage_v = bad;
        EXPECT_EQ(node::checkServoState(b), "nan");
    }
}
