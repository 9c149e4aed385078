// stride-truth-csv: the simulator's true trunk (and IMU) orientation of a log as fused angles, so
// plots can compare the estimator's EST_STATE fused pitch/roll with the truth. SIM_TRUTH carries
// quaternions only; the conversion is libs/math fusedFromQuat (fused angles paper).
// --impacts: one row per foot touchdown instead (contact rising after at least --min-air-s in the
// air): the landed foot's sole centre and yaw, the other foot's yaw and the walking direction
// q0 = (q_l + q_r)/2 of the steering paper's eq. (39) at that instant, and the landed sole's four
// corners (--foot-size, the kid's by default) for the feet-at-impact plot (Fig. 20-26 style).
#include <CLI/CLI.hpp>
#include <stride/sim_truth_t.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "stride/lcmtypes/checked.hpp"
#include "stride/logexport/lcmlog.hpp"
#include "stride/math/fused_angles.hpp"
#include "stride/planning/steering.hpp"

namespace {

Eigen::Quaterniond quatOf(const double* wxyz) {
    Eigen::Quaterniond q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
    const double n = q.norm();
    // A zero quaternion (message not filled) is reported as identity rather than NaN.
    if (!(n > 1e-9)) return Eigen::Quaterniond::Identity();
    q.coeffs() /= n;
    return q;
}

struct ImpactWriter {
    double min_air_s = 0.05;
    double length_m = 0.21, width_m = 0.13;
    double air_since_s[2] = {-1.0, -1.0};  // < 0: in contact
    bool started = false;
    void header(std::ostream& os) const {
        os << "utime,foot,x_m,y_m,yaw_rad,other_yaw_rad,q0_rad";
        for (int c = 1; c <= 4; ++c) os << ",c" << c << "x_m,c" << c << "y_m";
        os << '\n';
    }
    // Returns the rows written (0 or more) for one SIM_TRUTH sample.
    int sample(std::ostream& os, const stride::sim_truth_t& m) {
        const double t = m.utime * 1e-6;
        double yaw[2];
        for (int k = 0; k < 2; ++k)
            yaw[k] = stride::math::fusedFromQuat(quatOf(m.foot_quat_wxyz[k])).fused_yaw;
        int rows = 0;
        for (int k = 0; k < 2; ++k) {
            if (!m.contact[k]) {
                if (air_since_s[k] < 0.0) air_since_s[k] = t;
                continue;
            }
            const bool landed = started && air_since_s[k] >= 0.0 && t - air_since_s[k] >= min_air_s;
            air_since_s[k] = -1.0;
            if (!landed) continue;
            const double q0 = stride::planning::walkingDirection(yaw[0], yaw[1]);
            os << m.utime << ',' << k << ',' << m.foot_pos_m[k][0] << ',' << m.foot_pos_m[k][1]
               << ',' << yaw[k] << ',' << yaw[1 - k] << ',' << q0;
            const double c = std::cos(yaw[k]), s = std::sin(yaw[k]);
            const double hx[4] = {-0.5, 0.5, 0.5, -0.5}, hy[4] = {-0.5, -0.5, 0.5, 0.5};
            for (int i = 0; i < 4; ++i) {
                const double lx = hx[i] * length_m, ly = hy[i] * width_m;
                os << ',' << m.foot_pos_m[k][0] + c * lx - s * ly << ','
                   << m.foot_pos_m[k][1] + s * lx + c * ly;
            }
            os << '\n';
            ++rows;
        }
        started = true;
        return rows;
    }
};

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"SIM_TRUTH orientations of a log as fused angles (CSV)"};
    std::string log, out, channel = "SIM_TRUTH";
    app.add_option("log", log, "the .lcmlog file")->required();
    app.add_option("--out,-o", out, "output CSV (default: stdout)");
    app.add_option("--channel", channel, "channel of stride.sim_truth_t messages");
    bool impacts = false;
    ImpactWriter iw;
    std::vector<double> foot_size;
    app.add_flag("--impacts", impacts, "one row per foot touchdown (feet-at-impact plot, q0)");
    app.add_option("--min-air-s", iw.min_air_s, "--impacts: air time before a touchdown counts");
    app.add_option("--foot-size", foot_size, "--impacts: sole length and width [m]")->expected(2);
    CLI11_PARSE(app, argc, argv);
    if (foot_size.size() == 2) iw.length_m = foot_size[0], iw.width_m = foot_size[1];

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
    if (impacts)
        iw.header(os);
    else
        os << "log_utime,utime,base_fused_yaw_rad,base_fused_pitch_rad,base_fused_roll_rad,"
              "base_hemi,imu_fused_pitch_rad,imu_fused_roll_rad\n";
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
            if (impacts) {
                rows += iw.sample(os, m);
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
        std::fprintf(stderr, "stride-truth-csv: no %s %s in %s\n", channel.c_str(),
                     impacts ? "touchdown" : "message", log.c_str());
        if (!part.empty()) std::filesystem::remove(part);
        return 3;
    }
    if (!out.empty()) {
        file.close();
        std::filesystem::rename(part, out);
    }
    return 0;
}
