#include "stride/node/resource_usage.hpp"

#include <sys/resource.h>

#include <cstdio>

namespace stride::node {
namespace {

constexpr const char* kMarker = ": resources at exit: ";

int64_t us(const timeval& tv) {
    return static_cast<int64_t>(tv.tv_sec) * 1000000 + tv.tv_usec;
}

}  // namespace

ResourceUsage resourceUsageOfThisProcess() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    ResourceUsage u;
    u.cpu_user_us = us(ru.ru_utime);
    u.cpu_sys_us = us(ru.ru_stime);
    u.voluntary_switches = ru.ru_nvcsw;
    u.involuntary_switches = ru.ru_nivcsw;
    return u;
}

std::string formatResourceUsage(const std::string& name, const ResourceUsage& u) {
    char tail[160];
    std::snprintf(tail, sizeof tail,
                  "cpu_user_us %lld cpu_sys_us %lld voluntary_switches %lld "
                  "involuntary_switches %lld",
                  static_cast<long long>(u.cpu_user_us), static_cast<long long>(u.cpu_sys_us),
                  static_cast<long long>(u.voluntary_switches),
                  static_cast<long long>(u.involuntary_switches));
    return name + kMarker + tail;
}

std::optional<NamedResourceUsage> parseResourceUsage(const std::string& line) {
    const std::size_t at = line.find(kMarker);
    if (at == std::string::npos || at == 0) return std::nullopt;
    // The name is the last word before the marker (a launcher's log may prefix the line).
    const std::size_t start = line.find_last_of(" \t]", at - 1);
    NamedResourceUsage r;
    r.name = line.substr(start == std::string::npos ? 0 : start + 1,
                         at - (start == std::string::npos ? 0 : start + 1));
    if (r.name.empty()) return std::nullopt;
    long long v[4];
    char end = 0;
    const std::string tail = line.substr(at + std::char_traits<char>::length(kMarker));
    const int n = std::sscanf(tail.c_str(),
                              "cpu_user_us %lld cpu_sys_us %lld voluntary_switches %lld "
                              "involuntary_switches %lld%c",
                              &v[0], &v[1], &v[2], &v[3], &end);
    if (n != 4 && !(n == 5 && (end == '\n' || end == '\r'))) return std::nullopt;
    for (long long x : v) {
        if (x < 0) return std::nullopt;
    }
    r.usage = {v[0], v[1], v[2], v[3]};
    return r;
}

}  // namespace stride::node
