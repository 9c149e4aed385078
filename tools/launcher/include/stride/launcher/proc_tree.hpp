#pragma once
// Process tree queries from /proc (Linux): which live processes belong to a launched process,
// so a stop reaches the whole tree, also children that left its process group.

#include <sys/types.h>

#include <string>
#include <vector>

namespace stride::launcher {

struct ProcInfo {
    pid_t pid = 0;
    pid_t ppid = 0;
    pid_t pgid = 0;
    char state = '?';  // 'Z' zombie, ...
};

// Every process visible in /proc.
std::vector<ProcInfo> scanProcesses();

// Live (non-zombie) members of a launched process: everything in process group `pgid`, every
// descendant of `root` (if alive), and every descendant of `launcher` whose environment holds
// `marker` (NAME=VALUE; orphans re-parented to the launcher as child subreaper).
std::vector<pid_t> treeMembers(const std::vector<ProcInfo>& procs, pid_t pgid, pid_t root,
                               pid_t launcher, const std::string& marker);

// Live descendants of `ancestor` (not including it).
std::vector<pid_t> descendants(const std::vector<ProcInfo>& procs, pid_t ancestor);

// True when /proc/PID/environ contains the exact entry `entry`.
bool environContains(pid_t pid, const std::string& entry);

}  // namespace stride::launcher
