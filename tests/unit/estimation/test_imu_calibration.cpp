// The calibration file's contents: parse / format round trip, the nominal model for absent keys,
// untrusted values rejected with the key named.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "../temp_dir.hpp"
#include "stride/common/config.hpp"
#include "stride/estimation/imu_calibration.hpp"
#include "stride/estimation/state_estimator.hpp"

namespace se = stride::estimation;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using stride::common::Config;
using stride::common::ConfigError;

namespace {

const Quaterniond kNominal = Quaterniond(0.9, 0.1, -0.2, 0.05).normalized();

se::ImuCalibration parse(const std::string& yaml) {
    return se::parseImuCalibration(Config::fromString(yaml, "calibration.yaml"), kNominal);
}

// The ConfigError's message for `yaml`, "" if it parsed.
std::string error(const std::string& yaml) {
    try {
        parse(yaml);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(ImuCalibrationFile, EmptyFileIsTheNominalModel) {
    const auto c = parse("{}");
    EXPECT_FALSE(c.have_offset);
    EXPECT_FALSE(c.have_bias);
    EXPECT_EQ(c.imu_to_trunk.coeffs(), kNominal.coeffs());  // robot.yaml's mounting kept
    EXPECT_EQ(c.scale.low_scale, 1.0);
    EXPECT_EQ(c.scale.high_scale, 1.0);
    EXPECT_TRUE(std::isnan(c.gyro_bias_temperature_c));
}

TEST(ImuCalibrationFile, FormatThenParseIsExact) {
    se::ImuCalibration c;
    c.scale.low_temperature_c = 21.37;
    c.scale.low_scale = 0.9731234567891234;
    c.scale.high_temperature_c = 48.1;
    c.scale.high_scale = 1.0123456789012345;
    c.imu_to_trunk =
        Quaterniond(0.99997223144426095, 0.001014815759690855, -0.0073828510319179667, 1e-9)
            .normalized();
    c.have_offset = true;
    c.gyro_bias_rad_s = Vector3d(0.0091975684113906608, -0.0080029004499237322, 4.8e-3);
    c.gyro_bias_temperature_c = 36.6;
    c.have_bias = true;
    const std::string text = se::formatImuCalibration(c, "orientation \"offset\" \\ done");
    const auto r = parse(text);
    EXPECT_EQ(r.scale.low_temperature_c, c.scale.low_temperature_c);
    EXPECT_EQ(r.scale.low_scale, c.scale.low_scale);
    EXPECT_EQ(r.scale.high_temperature_c, c.scale.high_temperature_c);
    EXPECT_EQ(r.scale.high_scale, c.scale.high_scale);
    ASSERT_TRUE(r.have_offset);
    // Normalising an already unit quaternion may move the last bit; nothing more.
    EXPECT_NEAR((r.imu_to_trunk.coeffs() - c.imu_to_trunk.coeffs()).norm(), 0.0, 1e-15);
    ASSERT_TRUE(r.have_bias);
    EXPECT_EQ(r.gyro_bias_rad_s, c.gyro_bias_rad_s);
    EXPECT_EQ(r.gyro_bias_temperature_c, 36.6);
    // The note is free text: quotes and backslashes survive, so the file stays valid YAML.
    EXPECT_EQ(Config::fromString(text).section("info").get<std::string>("last"),
              "orientation \"offset\" \\ done");
}

TEST(ImuCalibrationFile, WithoutOffsetOrBiasTheFileSaysNothingOfThem) {
    const std::string text = se::formatImuCalibration(se::ImuCalibration{}, "scale only");
    EXPECT_EQ(text.find("imu_to_trunk_wxyz"), std::string::npos);
    EXPECT_EQ(text.find("gyro_bias"), std::string::npos);
    const auto r = parse(text);
    EXPECT_FALSE(r.have_offset);
    EXPECT_FALSE(r.have_bias);
}

TEST(ImuCalibrationFile, UntrustedValuesAreRejectedNamingTheKey) {
    EXPECT_NE(error("gyro_scale: {low_scale: 2.0}").find("low_scale"), std::string::npos);
    EXPECT_NE(error("gyro_scale: {high_temperature_c: 400}").find("high_temperature_c"),
              std::string::npos);
    EXPECT_NE(error("imu_to_trunk_wxyz: [1, 0, 0]").find("imu_to_trunk_wxyz"), std::string::npos);
    EXPECT_NE(error("imu_to_trunk_wxyz: [0, 0, 0, 0]").find("imu_to_trunk_wxyz"),
              std::string::npos);
    EXPECT_NE(error("imu_to_trunk_wxyz: [.nan, 0, 0, 1]").find("imu_to_trunk_wxyz"),
              std::string::npos);
    EXPECT_NE(error("gyro_bias_rad_s: [0, 1e3, 0]").find("gyro_bias_rad_s"), std::string::npos);
    EXPECT_NE(error("gyro_bias_rad_s: [0, 0, 0]\ngyro_bias_temperature_c: 900")
                  .find("gyro_bias_temperature_c"),
              std::string::npos);
    EXPECT_NE(error("gyro_bias: [0, 0, 0]").find("gyro_bias"), std::string::npos);  // misspelt
    // low >= high temperature: the scale model itself refuses.
    EXPECT_THROW(parse("gyro_scale: {low_temperature_c: 50, high_temperature_c: 40}"),
                 std::invalid_argument);
    EXPECT_EQ(error("gyro_scale: {low_scale: 0.98}\ninfo: {last: anything}"), "");
}

TEST(ImuCalibrationFile, SavedThenLoadedIsTheSameAndNoFileIsTheNominalModel) {
    stride::test_util::TempDir dir("imu_calibration_file");
    const std::string path = dir.str() + "/calibration.yaml";
    const auto none = se::loadImuCalibrationFile(path, kNominal);
    EXPECT_FALSE(none.from_file);
    EXPECT_EQ(none.calibration.imu_to_trunk.coeffs(), kNominal.coeffs());
    EXPECT_FALSE(none.calibration.have_bias);

    se::ImuCalibration c;
    c.gyro_bias_rad_s = Vector3d(0.01, -0.02, 0.003);
    c.gyro_bias_temperature_c = 31.5;
    c.have_bias = true;
    c.imu_to_trunk = kNominal;
    se::saveImuCalibrationFile(path, c, "test \"note\"");
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    const auto back = se::loadImuCalibrationFile(path, Quaterniond::Identity());
    EXPECT_TRUE(back.from_file);
    EXPECT_TRUE(back.calibration.have_bias);
    EXPECT_EQ(back.calibration.gyro_bias_rad_s, c.gyro_bias_rad_s);
    EXPECT_EQ(back.calibration.gyro_bias_temperature_c, 31.5);
    // No offset in the file: the nominal mounting passed in is kept.
    EXPECT_EQ(back.calibration.imu_to_trunk.coeffs(), Quaterniond::Identity().coeffs());

    EXPECT_THROW(se::saveImuCalibrationFile(dir.str() + "/no/such/dir/c.yaml", c, ""),
                 std::runtime_error);
}

TEST(StateEstimatorRobotFile, TakesTheImuMountingTheSoleOffsetAndTheTrunkOfTheRobotDescription) {
    stride::robot::RobotYaml robot;
    robot.imu.rpy_rad = {0.1, -0.2, 0.3};
    robot.imu.position_m = {-0.03, 0.0, 0.05};
    robot.body.sole_below_ankle_m = 0.04;
    robot.body.trunk_link = "torso";
    const auto f = se::stateEstimatorRobot(robot);
    const Eigen::Matrix3d expected =
        (Eigen::AngleAxisd(0.3, Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.2, Vector3d::UnitY()) *
         Eigen::AngleAxisd(0.1, Vector3d::UnitX()))
            .toRotationMatrix();
    EXPECT_LT((f.nominal_imu_to_trunk.toRotationMatrix() - expected).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_EQ(f.geometry.imu_position_m, Vector3d(-0.03, 0.0, 0.05));
    EXPECT_EQ(f.geometry.sole_below_ankle_m, 0.04);
    EXPECT_EQ(f.geometry.trunk_link, "torso");

    // The kid's robot.yaml: IMU 3 cm behind and 5 cm above the trunk origin, axes aligned.
    const auto kid = se::stateEstimatorRobot(stride::robot::loadRobotYaml(
        std::string(STRIDE_SOURCE_DIR) + "/config/robots/kid/robot.yaml"));
    EXPECT_EQ(kid.nominal_imu_to_trunk.coeffs(), Quaterniond::Identity().coeffs());
    EXPECT_EQ(kid.geometry.imu_position_m, Vector3d(-0.03, 0.0, 0.05));
    EXPECT_EQ(kid.geometry.sole_below_ankle_m, 0.039);
    EXPECT_EQ(kid.geometry.trunk_link, "trunk");
}
