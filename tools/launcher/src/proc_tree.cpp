#include "stride/launcher/proc_tree.hpp"

#include <dirent.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace stride::launcher {

std::vector<ProcInfo> scanProcesses() {
    std::vector<ProcInfo> out;
    DIR* d = opendir("/proc");
    if (d == nullptr) return out;
    while (dirent* e = readdir(d)) {
        char* end = nullptr;
        const long pid = std::strtol(e->d_name, &end, 10);
        if (*end != '\0' || pid <= 0) continue;
        std::ifstream f(std::string("/proc/") + e->d_name + "/stat");
        std::string s;
        if (!std::getline(f, s)) continue;  // exited meanwhile
        // comm may hold spaces and parentheses: fields follow the last ')'.
        const auto rp = s.rfind(')');
        if (rp == std::string::npos) continue;
        std::istringstream rest(s.substr(rp + 1));
        ProcInfo p;
        p.pid = static_cast<pid_t>(pid);
        rest >> p.state >> p.ppid >> p.pgid;
        if (!rest) continue;
        out.push_back(p);
    }
    closedir(d);
    return out;
}

std::vector<pid_t> descendants(const std::vector<ProcInfo>& procs, pid_t ancestor) {
    std::multimap<pid_t, const ProcInfo*> children;
    for (const auto& p : procs) children.emplace(p.ppid, &p);
    std::vector<pid_t> out;
    std::vector<pid_t> stack{ancestor};
    std::set<pid_t> seen{ancestor};
    while (!stack.empty()) {
        const pid_t cur = stack.back();
        stack.pop_back();
        auto [b, e] = children.equal_range(cur);
        for (auto it = b; it != e; ++it) {
            const ProcInfo* c = it->second;
            if (!seen.insert(c->pid).second) continue;
            if (c->state != 'Z') out.push_back(c->pid);
            stack.push_back(c->pid);
        }
    }
    return out;
}

bool environContains(pid_t pid, const std::string& entry) {
    std::ifstream f("/proc/" + std::to_string(pid) + "/environ", std::ios::binary);
    if (!f) return false;
    std::string item;
    while (std::getline(f, item, '\0'))
        if (item == entry) return true;
    return false;
}

std::vector<pid_t> treeMembers(const std::vector<ProcInfo>& procs, pid_t pgid, pid_t root,
                               pid_t launcher, const std::string& marker) {
    std::set<pid_t> out;
    for (const auto& p : procs)
        if (p.pgid == pgid && p.state != 'Z') out.insert(p.pid);
    if (root > 0) {
        for (const auto& p : procs)
            if (p.pid == root && p.state != 'Z') out.insert(root);
        for (pid_t d : descendants(procs, root)) out.insert(d);
    }
    if (!marker.empty()) {
        for (pid_t d : descendants(procs, launcher))
            if (out.count(d) == 0 && environContains(d, marker)) out.insert(d);
    }
    return {out.begin(), out.end()};
}

}  // namespace stride::launcher
