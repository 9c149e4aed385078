// stride-teleop: publishes WALK_CMD (m/s, rad/s) at a fixed wall-clock rate.
//   keyboard (default, in a terminal): w/s forward/back, a/d left/right, q/e turn left/right,
//     space stop (walk false, zero velocity), x or Ctrl-C quit (publishes a stop first).
//   one-shot: --vx --vy --wz --duration S: walk with that command for S seconds, then stop.
// walking_control maps the metric command onto the gait command (config walking_control
// command_map) and stops at the next step boundary when WALK_CMD stops arriving.

#include <poll.h>
#include <termios.h>
#include <unistd.h>
#include <lcm/lcm-cpp.hpp>

#include <CLI/CLI.hpp>
#include <stride/walk_cmd_t.hpp>

#include "stride/node/group_clock.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) {
    g_stop = 1;
}

struct RawTerminal {
    termios saved{};
    bool ok = false;
    RawTerminal() {
        if (!isatty(STDIN_FILENO) || tcgetattr(STDIN_FILENO, &saved) != 0) return;
        termios raw = saved;
        raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
        raw.c_cc[VMIN] = 0;
        raw.c_cc[VTIME] = 0;
        ok = tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
    }
    ~RawTerminal() {
        if (ok) tcsetattr(STDIN_FILENO, TCSANOW, &saved);
    }
};

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Stride teleop: WALK_CMD from the keyboard or the command line"};
    std::string url;
    double rate_hz = 20.0, vx = 0, vy = 0, wz = 0, duration = -1;
    double step_vx = 0.02, step_vy = 0.01, step_wz = 0.1;
    double max_vx = 0.3, max_vy = 0.15, max_wz = 1.0;
    app.add_option("--lcm-url", url, "LCM URL (default: $LCM_DEFAULT_URL)");
    app.add_option("--rate", rate_hz, "publish rate, Hz")->check(CLI::Range(1.0, 200.0));
    app.add_option("--vx", vx, "one-shot forward velocity, m/s");
    app.add_option("--vy", vy, "one-shot left velocity, m/s");
    app.add_option("--wz", wz, "one-shot turn rate (counter-clockwise), rad/s");
    app.add_option("--duration", duration, "one-shot: walk this long (s), then stop");
    app.add_option("--step-vx", step_vx, "keyboard increment of vx, m/s");
    app.add_option("--step-vy", step_vy, "keyboard increment of vy, m/s");
    app.add_option("--step-wz", step_wz, "keyboard increment of wz, rad/s");
    CLI11_PARSE(app, argc, argv);

    lcm::LCM lcm(url);
    if (!lcm.good()) {
        std::fprintf(stderr, "stride-teleop: cannot open LCM (%s); is LCM_DEFAULT_URL set?\n",
                     url.empty() ? "default URL" : url.c_str());
        return 1;
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const auto period = std::chrono::duration<double>(1.0 / rate_hz);

    // Stamped in the group's clock: a lockstep group refuses wall-clock stamps as "future".
    stride::node::GroupClock clock(lcm);
    stride::walk_cmd_t m{};
    m.source = "teleop";
    auto send = [&](bool walk, double x, double y, double z) {
        m.utime = clock.nowUs();
        m.walk = walk;
        m.vx_m_s = x;
        m.vy_m_s = y;
        m.wz_rad_s = z;
        lcm.publish("WALK_CMD", &m);
    };
    auto sendStop = [&] {
        for (int i = 0; i < std::max(1, static_cast<int>(0.5 * rate_hz)); ++i) {
            send(false, 0, 0, 0);
            std::this_thread::sleep_for(period);
        }
    };

    if (duration >= 0.0) {  // one-shot
        const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration);
        std::printf("walking vx %.3f m/s vy %.3f m/s wz %.3f rad/s for %.1f s\n", vx, vy, wz,
                    duration);
        while (!g_stop && std::chrono::steady_clock::now() < end) {
            send(true, vx, vy, wz);
            std::this_thread::sleep_for(period);
        }
        sendStop();
        return 0;
    }

    RawTerminal term;
    if (!term.ok) {
        std::fprintf(stderr,
                     "stride-teleop: stdin is not a terminal; use --duration for one-shot\n");
        return 2;
    }
    std::printf("w/s forward/back, a/d left/right, q/e turn, space stop, x quit\n");
    bool walk = false;
    vx = vy = wz = 0;
    while (!g_stop) {
        pollfd p{STDIN_FILENO, POLLIN, 0};
        if (poll(&p, 1, 0) > 0) {
            char c = 0;
            while (read(STDIN_FILENO, &c, 1) == 1) {
                switch (c) {
                    case 'w':
                        vx += step_vx;
                        walk = true;
                        break;
                    case 's':
                        vx -= step_vx;
                        walk = true;
                        break;
                    case 'a':
                        vy += step_vy;
                        walk = true;
                        break;
                    case 'd':
                        vy -= step_vy;
                        walk = true;
                        break;
                    case 'q':
                        wz += step_wz;
                        walk = true;
                        break;
                    case 'e':
                        wz -= step_wz;
                        walk = true;
                        break;
                    case ' ':
                        vx = vy = wz = 0;
                        walk = false;
                        break;
                    case 'x':
                        g_stop = 1;
                        break;
                    default:
                        break;
                }
                vx = std::clamp(vx, -max_vx, max_vx);
                vy = std::clamp(vy, -max_vy, max_vy);
                wz = std::clamp(wz, -max_wz, max_wz);
                std::printf("\r%s vx %+.3f m/s  vy %+.3f m/s  wz %+.3f rad/s   ",
                            walk ? "walk" : "stop", vx, vy, wz);
                std::fflush(stdout);
            }
        }
        send(walk, vx, vy, wz);
        std::this_thread::sleep_for(period);
    }
    std::printf("\n");
    sendStop();
    return 0;
}
