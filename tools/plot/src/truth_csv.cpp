// stride-truth-csv: the simulator's true trunk (and IMU) orientation of a log as fused angles, so
// plots can compare the estimator's EST_STATE fused pitch/roll with the truth. SIM_TRUTH carries
// quaternions only; the conversion is libs/math fusedFromQuat (fused angles paper).
#include <CLI/CLI.hpp>
#include <stride/sim_truth_t.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "stride/lcmtypes/checked.hpp"
#include "stride/logexport/lcmlog.hpp"
#include "stride/math/fused_angles.hpp"

namespace {

Eigen::Quaterniond quatOf(const double* wxyz) {
    Eigen::Quaterniond q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
    const double n = q.norm();
    // A zero quaternion (message not filled) is reported as identity rather than NaN.
    if (!(n > 1e-9)) return Eigen::Quaterniond::Identity();
    q.coeffs() /= n;
    return q;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"SIM_TRUTH orientations of a log as fused angles (CSV)"};
    std::string log, out, channel = "SIM_TRUTH";
    app.add_option("log", log, "the .lcmlog file")->required();
    app.add_option("--out,-o", out, "output CSV (default: stdout)");
    app.add_option("--channel", channel, "channel of stride.sim_truth_t messages");
    CLI11_PARSE(app, argc, argv);

    std::ofstream file;
    std::string part;
    if (!out.empty()) {
        part = out + ".part";
        file.open(part);
        if (!file) {
            std::fprintf(stderr, "stride-truth-csv: cannot write %s\n", part.c_str());
            return 1;
        }
    }
    std::ostream& os = out.empty() ? std::cout : file;
    os << "log_utime,utime,base_fused_yaw_rad,base_fused_pitch_rad,base_fused_roll_rad,base_hemi,"
          "imu_fused_pitch_rad,imu_fused_roll_rad\n";
    os.precision(9);
    int64_t rows = 0, bad = 0;
    try {
        stride::logexport::LogReader reader(log);
        stride::logexport::LogEvent ev;
        stride::sim_truth_t m{};
        while (reader.next(ev)) {
            if (ev.channel != channel) continue;
            if (!stride::lcmtypes::safeDecode(ev.data.data(), ev.data.size(), m).ok()) {
                ++bad;
                continue;
            }
            const auto b = stride::math::fusedFromQuat(quatOf(m.base_quat_wxyz));
            const auto i = stride::math::fusedFromQuat(quatOf(m.imu_quat_wxyz));
            os << ev.timestamp_us << ',' << m.utime << ',' << b.fused_yaw << ',' << b.fused_pitch
               << ',' << b.fused_roll << ',' << (b.hemi ? 1 : 0) << ',' << i.fused_pitch << ','
               << i.fused_roll << '\n';
            ++rows;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "stride-truth-csv: %s\n", e.what());
        return 1;
    }
    if (bad > 0)
        std::fprintf(stderr, "stride-truth-csv: %lld undecodable messages on %s skipped\n",
                     static_cast<long long>(bad), channel.c_str());
    if (rows == 0) {
        std::fprintf(stderr, "stride-truth-csv: no %s message in %s\n", channel.c_str(),
                     log.c_str());
        if (!part.empty()) std::filesystem::remove(part);
        return 3;
    }
    if (!out.empty()) {
        file.close();
        std::filesystem::rename(part, out);
    }
    return 0;
}
