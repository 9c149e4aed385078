#pragma once
// What an OS process cost over its life: CPU time and context switches (getrusage RUSAGE_SELF,
// summed over its threads, LCM's receive thread included). Unlike wall-clock figures these do not
// depend on the machine's load, so they measure the lockstep protocol's cost per simulated
// millisecond (issue 17): every datagram delivered is a wake-up (a voluntary switch) of the
// receiving thread, and its CPU time is what moving it costs.
//
// Each process prints one line at exit (processMain); `stride-bench-report --process-logs DIR`
// reads them back from the launcher's per-process logs:
//   "<name>: resources at exit: cpu_user_us U cpu_sys_us S voluntary_switches V
//    involuntary_switches I"

#include <cstdint>
#include <optional>
#include <string>

namespace stride::node {

struct ResourceUsage {
    int64_t cpu_user_us = 0;
    int64_t cpu_sys_us = 0;
    int64_t voluntary_switches = 0;    // blocking waits (a read, poll or futex that slept)
    int64_t involuntary_switches = 0;  // preemptions
    int64_t cpuUs() const { return cpu_user_us + cpu_sys_us; }
};

// This OS process so far (all its threads).
ResourceUsage resourceUsageOfThisProcess();

// The exit line (without a newline) and its reader; nullopt for any other line.
std::string formatResourceUsage(const std::string& name, const ResourceUsage& u);
struct NamedResourceUsage {
    std::string name;
    ResourceUsage usage;
};
std::optional<NamedResourceUsage> parseResourceUsage(const std::string& line);

}  // namespace stride::node
