// S11 on the kid robot (steering paper §7, issue 16 item 5; issue 19 item 2): event-based steering
// with the closed-loop gait on the step plan (config/overlays/closed-loop.yaml + step-plan.yaml +
// steering.yaml), the four targets of the paper's Fig. 20–26 scaled to the kid's 0.1 m/s (the
// paper's robot walks ~0.4 m/s over 6 m; here distances are divided by 4, the door offset 0.5 m
// -> 0.3 m as it is the kid's lateral reach in ~10 steps):
//   (a) steer_initial_error: 2 s turning at 0.3 rad/s (a yaw and a lateral error), then C = 0;
//   (b) steer_turn_round: C = 180°;
//   (c) steer_door: door y = −0.3 m, k1 = 0.8 (eq. 53);
//   (d) steer_destinations: (1.5, 0.5) m then (1.5, −0.5) m (eq. 54–55).
// All on the fast lockstep runner (runFast: the same processes in one OS process, simulated
// time; these tests do not test the transport). From SIM_TRUTH: no fall; the walking direction
// q0 = (q_l + q_r)/2 (eq. 39) from the true foot yaws at each touchdown (stride-truth-csv
// --impacts, the feet-at-impact plot's data) and the CoM path, both relative to the robot's start
// pose (the planner's odometry frame: origin at the standing robot's CoM, x along its heading).

#include <gtest/gtest.h>

#include <stride/sim_truth_t.hpp>
#include <stride/step_plan_t.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "harness.hpp"

using namespace stride::testing;

namespace {

constexpr double kDeg = M_PI / 180.0;

double yawOf(const double q[4]) {
    return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}
double wrap(double a) {
    return std::remainder(a, 2.0 * M_PI);
}

struct Impact {
    double t_s = 0.0;
    double q0_rad = 0.0;              // relative to the start heading
    double trunk_minus_q0_rad = 0.0;  // the trunk's yaw (SIM_TRUTH base) minus q0
};

struct Steered {
    bool fell = false;
    double fell_at_s = -1.0, end_s = 0.0;
    std::vector<Impact> impacts;
    std::vector<double> t_s;                            // SIM_TRUTH samples
    std::vector<double> trunk_yaw_rad;                  // SIM_TRUTH base yaw, start frame
    std::vector<Eigen::Vector2d> com_m;                 // CoM, start frame
    double max_turn_rad = 0.0;                          // largest planned turn per step (STEP_PLAN)
    double mean_q0(double from_s, double to_s) const {  // circular mean over [from, to]
        double s = 0, c = 0;
        for (const auto& i : impacts)
            if (i.t_s >= from_s && i.t_s <= to_s) s += std::sin(i.q0_rad), c += std::cos(i.q0_rad);
        return std::atan2(s, c);
    }
    Eigen::Vector2d meanCom(double from_s, double to_s) const {
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        int n = 0;
        for (std::size_t k = 0; k < t_s.size(); ++k)
            if (t_s[k] >= from_s && t_s[k] <= to_s) sum += com_m[k], ++n;
        return n > 0 ? Eigen::Vector2d(sum / n) : Eigen::Vector2d::Constant(NAN);
    }
};

// Runs the scenario on the steering stack and reads the truth back.
Steered runSteered(const std::string& scenario) {
    const std::string o = sourceDir() + "/config/overlays/";
    const auto run = runFast("steering_" + scenario, scenario,
                             {"CONFIG_OVERLAY=" + o + "closed-loop.yaml:" + o +
                              "step-plan.yaml:" + o + "steering.yaml"});
    EXPECT_EQ(run.exit_code, 0) << readFile(run.launcherLog());
    Steered r;
    const LogReader log(run.logPath());
    const auto truth = log.decode<stride::sim_truth_t>("SIM_TRUTH");
    EXPECT_GT(truth.size(), 1000u);
    if (truth.empty()) return r;
    const Eigen::Vector2d c0(truth.front().com_pos_m[0], truth.front().com_pos_m[1]);
    const double yaw0 = yawOf(truth.front().base_quat_wxyz);
    const Eigen::Matrix2d to_start = Eigen::Rotation2Dd(-yaw0).toRotationMatrix();
    for (const auto& t : truth) {
        const double ts = t.utime * 1e-6;
        r.end_s = ts;
        if (t.fallen && !r.fell) r.fell = true, r.fell_at_s = ts;
        r.t_s.push_back(ts);
        r.trunk_yaw_rad.push_back(wrap(yawOf(t.base_quat_wxyz) - yaw0));
        r.com_m.push_back(to_start * (Eigen::Vector2d(t.com_pos_m[0], t.com_pos_m[1]) - c0));
    }
    for (const auto& p : log.decode<stride::step_plan_t>("STEP_PLAN"))
        if (p.valid) r.max_turn_rad = std::max(r.max_turn_rad, std::abs(p.landing_yaw_rad));
    // q0 at every touchdown, from the tool that draws the feet-at-impact plot.
    const std::string csv = run.dir + "/impacts.csv";
    EXPECT_EQ(shell(binDir() + "/stride-truth-csv " + run.logPath() + " --impacts --out " + csv),
              0);
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);  // utime,foot,x_m,y_m,yaw_rad,other_yaw_rad,q0_rad,...
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string f[7];
        for (auto& x : f) std::getline(ss, x, ',');
        Impact i{std::stod(f[0]) * 1e-6, wrap(std::stod(f[6]) - yaw0)};
        // The touchdown is a SIM_TRUTH sample: its trunk yaw is the sample's at that time.
        const auto k = static_cast<std::size_t>(
            std::lower_bound(r.t_s.begin(), r.t_s.end(), i.t_s - 1e-7) - r.t_s.begin());
        if (k < r.t_s.size()) i.trunk_minus_q0_rad = wrap(r.trunk_yaw_rad[k] - i.q0_rad);
        r.impacts.push_back(i);
    }
    EXPECT_GT(r.impacts.size(), 20u);
    EXPECT_FALSE(r.fell) << scenario << " fell at " << r.fell_at_s << " s";
    // The per-step turn is the saturated error of eq. (51): at most Q_sat = 9°.
    EXPECT_LE(r.max_turn_rad, 9.0 * kDeg + 1e-9);
    return r;
}

// Time to reach: the first touchdown after from_s with q0 within tol of the target (-1: never).
double reachTime(const Steered& r, double from_s, double target_rad, double tol_rad) {
    for (const auto& i : r.impacts)
        if (i.t_s >= from_s && std::abs(wrap(i.q0_rad - target_rad)) <= tol_rad) return i.t_s;
    return -1.0;
}

}  // namespace

// (a) A yaw and lateral error, then C = 0 (eq. 49): q0 returns to the x axis.
TEST(Steering, KidInitialErrorWalkingDirectionReturnsToTheXAxis) {
    const Steered r = runSteered("steer_initial_error");
    // The gait's own yaw swings (single steps of 10-15 deg) make the per-touchdown q0 noisy:
    // the final direction is the mean over the last 8 s (~16 touchdowns).
    const double q0_before = r.mean_q0(4.0, 5.0), q0_end = r.mean_q0(r.end_s - 8.0, r.end_s);
    const double reached = reachTime(r, 4.0, 0.0, 5.0 * kDeg);
    const Eigen::Vector2d end = r.meanCom(r.end_s - 2.0, r.end_s);
    std::printf(
        "S11a kid: q0 at the start of steering %.1f deg, over the last 8 s %.1f deg (target 0), "
        "first within 5 deg at t = %.1f s, lateral offset at the end %.3f m, planned turn max "
        "%.2f deg/step, fell %d\n",
        q0_before / kDeg, q0_end / kDeg, reached, end.y(), r.max_turn_rad / kDeg, r.fell);
    EXPECT_GT(std::abs(q0_before), 15.0 * kDeg);  // there was an error to correct
    EXPECT_LT(std::abs(q0_end), 6.0 * kDeg);
    EXPECT_GT(reached, 0.0);
}

// (b) C = 180°: the robot turns round and walks along −x (q0 → 180°).
TEST(Steering, KidTurnsRoundAndWalksAlongMinusX) {
    const Steered r = runSteered("steer_turn_round");
    const double q0_end = r.mean_q0(r.end_s - 8.0, r.end_s);
    const double reached = reachTime(r, 4.0, M_PI, 10.0 * kDeg);
    const Eigen::Vector2d a = r.meanCom(r.end_s - 8.5, r.end_s - 7.5);
    const Eigen::Vector2d b = r.meanCom(r.end_s - 1.0, r.end_s);
    std::printf(
        "S11b kid: q0 over the last 8 s %.1f deg (target 180), first within 10 deg of 180 at t "
        "= %.1f s, CoM x velocity over the last 8 s %.3f m/s, largest planned turn %.2f "
        "deg/step, fell %d\n",
        q0_end / kDeg, reached, (b.x() - a.x()) / 7.5, r.max_turn_rad / kDeg, r.fell);
    EXPECT_LT(std::abs(wrap(q0_end - M_PI)), 20.0 * kDeg);
    EXPECT_GT(reached, 0.0);
    EXPECT_LT(b.x() - a.x(), -0.25);        // walking along −x
    EXPECT_GT(r.max_turn_rad, 8.0 * kDeg);  // saturated while turning round
}

// (c) The door y^d = −0.3 m with k1 = 0.8 (eq. 53): the path converges to the line, q0 → 0.
// Means over the last 8 s: the gait's q0 swings ±15–25° about its mean over ~6 s (as it did
// steered on the trunk yaw).
TEST(Steering, KidDoorPathConvergesToTheLine) {
    constexpr double kDoorY_m = -0.3;  // as in the scenario
    const Steered r = runSteered("steer_door");
    const double q0_end = r.mean_q0(r.end_s - 8.0, r.end_s);
    const Eigen::Vector2d end = r.meanCom(r.end_s - 8.0, r.end_s);
    double reached = -1.0;  // first time the CoM is within 5 cm of the line
    for (std::size_t k = 0; k < r.t_s.size() && reached < 0; ++k)
        if (std::abs(r.com_m[k].y() - kDoorY_m) < 0.05) reached = r.t_s[k];
    // The trunk's yaw against q0 at the touchdowns (what steering on the trunk yaw would see).
    double sq = 0.0, most = 0.0;
    for (const auto& i : r.impacts) {
        sq += i.trunk_minus_q0_rad * i.trunk_minus_q0_rad;
        most = std::max(most, std::abs(i.trunk_minus_q0_rad));
    }
    std::printf(
        "S11c kid: CoM y over the last 8 s %.3f m (door %.2f, error %.3f m), first within 5 cm "
        "at t = %.1f s, q0 %.1f deg (target 0); trunk yaw - q0 at touchdowns RMS %.2f deg, max "
        "%.2f deg; fell %d\n",
        end.y(), kDoorY_m, end.y() - kDoorY_m, reached, q0_end / kDeg,
        std::sqrt(sq / std::max<double>(1.0, static_cast<double>(r.impacts.size()))) / kDeg,
        most / kDeg, r.fell);
    EXPECT_LT(std::abs(end.y() - kDoorY_m), 0.1);
    EXPECT_LT(std::abs(q0_end), 10.0 * kDeg);
}

// (d) Destinations (1.5, 0.5) m and (1.5, −0.5) m (eq. 54–55): each passed within a radius.
TEST(Steering, KidReachesBothDestinations) {
    constexpr double kRadius_m = 0.25;  // arrival radius 0.15 m + the odometry's drift
    const Eigen::Vector2d d1(1.5, 0.5), d2(1.5, -0.5);
    constexpr double kSwitch_s = 24.0;  // the second NAV_GOAL (scenario)
    const Steered r = runSteered("steer_destinations");
    double best[2] = {1e9, 1e9}, at[2] = {-1, -1};
    for (std::size_t k = 0; k < r.t_s.size(); ++k) {
        const int i = r.t_s[k] < kSwitch_s ? 0 : 1;
        const double d = (r.com_m[k] - (i == 0 ? d1 : d2)).norm();
        if (d < best[i]) best[i] = d, at[i] = r.t_s[k];
    }
    std::printf(
        "S11d kid: closest to (1.5, 0.5) %.3f m at t = %.1f s, to (1.5, -0.5) %.3f m at t = "
        "%.1f s (radius %.2f m), fell %d\n",
        best[0], at[0], best[1], at[1], kRadius_m, r.fell);
    EXPECT_LT(best[0], kRadius_m);
    EXPECT_LT(best[1], kRadius_m);
}
