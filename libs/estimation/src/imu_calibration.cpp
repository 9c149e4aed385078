#include "stride/estimation/imu_calibration.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace stride::estimation {

ImuCalibration parseImuCalibration(const common::Config& f,
                                   const Eigen::Quaterniond& nominal_imu_to_trunk) {
    ImuCalibration c;
    c.imu_to_trunk = nominal_imu_to_trunk;
    auto s = f.optionalSection("gyro_scale");
    c.scale.low_temperature_c =
        s.getInRange("low_temperature_c", c.scale.low_temperature_c, -60, 150);
    c.scale.low_scale = s.getInRange("low_scale", c.scale.low_scale, 0.5, 1.5);
    c.scale.high_temperature_c =
        s.getInRange("high_temperature_c", c.scale.high_temperature_c, -60, 150);
    c.scale.high_scale = s.getInRange("high_scale", c.scale.high_scale, 0.5, 1.5);
    validate(c.scale);
    if (f.has("imu_to_trunk_wxyz")) {
        const auto q = f.getVector("imu_to_trunk_wxyz", 4, {});
        const Eigen::Quaterniond raw(q[0], q[1], q[2], q[3]);
        if (!(std::isfinite(raw.norm()) && raw.norm() > 0.5 && raw.norm() < 1.5))
            f.fail("imu_to_trunk_wxyz", "must be a unit quaternion (w, x, y, z)");
        c.imu_to_trunk = raw.normalized();
        c.have_offset = true;
    }
    if (f.has("gyro_bias_rad_s")) {
        const auto b = f.getVector("gyro_bias_rad_s", 3, {});
        c.gyro_bias_rad_s = Eigen::Vector3d(b[0], b[1], b[2]);
        // As the input check of IMU samples: a bias beyond any MEMS gyro's range is no bias.
        if (!(c.gyro_bias_rad_s.allFinite() && c.gyro_bias_rad_s.cwiseAbs().maxCoeff() <= 50.0))
            f.fail("gyro_bias_rad_s", "must be finite, |b| <= 50 rad/s per axis");
        c.have_bias = true;
        if (f.has("gyro_bias_temperature_c"))
            c.gyro_bias_temperature_c = f.getInRange("gyro_bias_temperature_c", 0.0, -60, 150);
    }
    f.optionalSection("info").get<std::string>("last", "");  // free text, for people
    f.finish();
    return c;
}

std::string formatImuCalibration(const ImuCalibration& c, const std::string& note) {
    std::string out =
        "# IMU calibration of this robot, written by state_estimator (CALIB_CMD) and read at\n"
        "# its start-up. Delete it to return to the nominal IMU model of robot.yaml.\n";
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "gyro_scale:                # true rate = scale(T) * raw, saturated linear in T\n"
                  "  low_temperature_c: %.17g\n  low_scale: %.17g\n"
                  "  high_temperature_c: %.17g\n  high_scale: %.17g\n",
                  c.scale.low_temperature_c, c.scale.low_scale, c.scale.high_temperature_c,
                  c.scale.high_scale);
    out += buf;
    if (c.have_offset) {
        const auto& q = c.imu_to_trunk;
        std::snprintf(buf, sizeof buf,
                      "imu_to_trunk_wxyz: [%.17g, %.17g, %.17g, %.17g]   # v_trunk = q v_imu\n",
                      q.w(), q.x(), q.y(), q.z());
        out += buf;
    }
    if (c.have_bias) {
        std::snprintf(buf, sizeof buf,
                      "gyro_bias_rad_s: [%.17g, %.17g, %.17g]   # IMU frame, raw\n",
                      c.gyro_bias_rad_s[0], c.gyro_bias_rad_s[1], c.gyro_bias_rad_s[2]);
        out += buf;
        if (std::isfinite(c.gyro_bias_temperature_c)) {
            std::snprintf(buf, sizeof buf,
                          "gyro_bias_temperature_c: %.17g   # IMU temperature of the bias\n",
                          c.gyro_bias_temperature_c);
            out += buf;
        }
    }
    std::string quoted;
    for (char ch : note) {
        if (ch == '"' || ch == '\\') quoted += '\\';
        quoted += (ch == '\n' || ch == '\r') ? ' ' : ch;
    }
    out += "info:\n  last: \"" + quoted + "\"\n";
    return out;
}

LoadedImuCalibration loadImuCalibrationFile(const std::string& path,
                                            const Eigen::Quaterniond& nominal_imu_to_trunk) {
    LoadedImuCalibration l;
    l.from_file = std::filesystem::exists(path);
    if (l.from_file)
        l.calibration = parseImuCalibration(common::Config::loadFile(path), nominal_imu_to_trunk);
    else
        l.calibration.imu_to_trunk = nominal_imu_to_trunk;
    return l;
}

void saveImuCalibrationFile(const std::string& path, const ImuCalibration& c,
                            const std::string& note) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream o(tmp);
        o << formatImuCalibration(c, note);
        if (!o) throw std::runtime_error("cannot write the calibration file " + tmp);
    }
    std::filesystem::rename(tmp, path);
}

}  // namespace stride::estimation
