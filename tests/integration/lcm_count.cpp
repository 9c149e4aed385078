// stride-lcm-count: counts messages per channel on the live LCM network until `--idle` seconds
// pass without a message (after the first one), then prints "CHANNEL COUNT" lines. The replay
// test's receiver: it keeps every message (unbounded subscription queue), unlike a logger that
// must also write to disk.

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

namespace {
struct Counter {
    std::map<std::string, long> counts;
    void onMessage(const lcm::ReceiveBuffer*, const std::string& channel) { ++counts[channel]; }
};
}  // namespace

int main(int argc, char** argv) {
    const double idle_s = argc > 1 ? std::atof(argv[1]) : 2.0;
    const double max_wait_s = argc > 2 ? std::atof(argv[2]) : 60.0;
    lcm::LCM lc("udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304");
    if (!lc.good()) return 1;
    Counter c;
    lc.subscribe(".*", &Counter::onMessage, &c)->setQueueCapacity(0);
    std::fprintf(stderr, "stride-lcm-count: listening\n");
    const auto start = std::chrono::steady_clock::now();
    auto last = start;
    bool any = false;
    for (;;) {
        const int r = lc.handleTimeout(100);
        const auto now = std::chrono::steady_clock::now();
        if (r > 0) {
            any = true;
            last = now;
        } else if (any && std::chrono::duration<double>(now - last).count() > idle_s) {
            break;
        } else if (!any && std::chrono::duration<double>(now - start).count() > max_wait_s) {
            break;
        }
    }
    for (const auto& [ch, n] : c.counts) std::printf("%s %ld\n", ch.c_str(), n);
    return 0;
}
