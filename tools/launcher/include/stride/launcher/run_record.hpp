#pragma once
// The run record RUNDIR/launcher.state: what a tool needs to reach a running group (its
// launcher's pid, the namespaces it runs in, its LCM URL), written by `stride-launch run` before
// anything starts and marked `stopped` when the launcher ends. Every live tool joins a group the
// same way: `stride-launch nsexec` (tools/stride spy|lcm-spy|teleop|push|replay --into|exec)
// finds the run (given, or the newest running one), checks that its launcher is alive, enters its
// network (and user) namespace and sets LCM_DEFAULT_URL to the group's URL.
//
// Format: one "key<TAB>value" line each:
//   state running|stopped / group NAME / launcher_pid PID / launcher_start_ticks T /
//   started_unix_us US / started TEXT / isolated 0|1 / net_ns net:[INODE] / user_ns user:[INODE] /
//   lcm_url URL / (when stopped) stopped TEXT / exit_code N
// launcher_start_ticks is the start time of the pid (field 22 of /proc/PID/stat): a pid that was
// reused by another process after the launcher died does not pass for the launcher.

#include <cstdint>
#include <filesystem>
#include <string>

namespace stride::launcher {

constexpr const char* kRunRecordFile = "launcher.state";

struct RunRecord {
    std::string state = "running";  // running | stopped
    std::string group;
    int launcher_pid = 0;
    uint64_t launcher_start_ticks = 0;
    int64_t started_unix_us = 0;
    std::string started;  // local time, for messages
    bool isolated = false;
    std::string net_ns, user_ns;  // readlink of /proc/PID/ns/{net,user}
    std::string lcm_url;
    std::string stopped;  // local time when state is stopped
    int exit_code = 0;
};

// The record of the calling process (pid, start ticks, namespaces, time) for a group.
RunRecord recordForThisProcess(const std::string& group, bool isolated, const std::string& url);
// state stopped, the time now and the launcher's exit code.
void markStopped(RunRecord* r, int exit_code);
// Writes RUNDIR/launcher.state atomically (a temporary file renamed over it). Throws on error.
void writeRunRecord(const std::filesystem::path& run_dir, const RunRecord& r);
// Reads RUNDIR/launcher.state; false (with the reason in *why) when missing or malformed.
bool readRunRecord(const std::filesystem::path& run_dir, RunRecord* r, std::string* why);
// Start time of a process in clock ticks since boot (/proc/PID/stat field 22); 0 if it is gone.
uint64_t processStartTicks(int pid);

// "" when the run's launcher is alive, else why the run is not running (for the user), e.g.
// "the group stopped at 14:02:11 (exit code 0)".
std::string notRunningReason(const std::filesystem::path& run_dir, const RunRecord& r);

// The running group a tool should join: `run_dir` if not empty (an error if it is not running),
// else the run with the newest start among the folders of `runs_root` whose launcher is alive.
// Returns false with a message for the user in *why.
bool findRunningGroup(const std::filesystem::path& run_dir, const std::filesystem::path& runs_root,
                      std::filesystem::path* found, RunRecord* record, std::string* why);

// Enters the network namespace (and first the user namespace, for a launcher that made its own)
// of the recorded launcher, if they differ from the caller's. Returns "" or the problem.
std::string joinGroupNamespaces(const RunRecord& r);

}  // namespace stride::launcher
