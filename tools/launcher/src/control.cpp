#include "stride/launcher/control.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace stride::launcher {

namespace {

// sun_path holds 107 characters: longer paths are reached relative to their folder.
template <typename Fn>
int withSocketAddress(const std::string& path, Fn&& fn) {
    namespace fs = std::filesystem;
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::string use = path;
    int old_cwd = -1;
    if (path.size() >= sizeof(addr.sun_path)) {
        old_cwd = ::open(".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        const fs::path p(path);
        if (chdir(p.parent_path().c_str()) != 0)
            throw std::runtime_error(path + ": cannot enter the socket's folder");
        use = p.filename().string();
    }
    std::strncpy(addr.sun_path, use.c_str(), sizeof(addr.sun_path) - 1);
    const int r = fn(reinterpret_cast<sockaddr*>(&addr), static_cast<socklen_t>(sizeof addr));
    const int saved = errno;
    if (old_cwd >= 0) {
        (void)!fchdir(old_cwd);
        ::close(old_cwd);
    }
    errno = saved;
    return r;
}

}  // namespace

int listenControlSocket(const std::string& path) {
    ::unlink(path.c_str());
    const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
    if (withSocketAddress(path, [&](sockaddr* a, socklen_t l) { return ::bind(fd, a, l); }) != 0 ||
        ::listen(fd, 16) != 0) {
        const std::string e = std::strerror(errno);
        ::close(fd);
        throw std::runtime_error(path + ": cannot create the control socket: " + e);
    }
    return fd;
}

void writeAll(int fd, const std::string& s) {
    std::size_t off = 0;
    const auto start = std::chrono::steady_clock::now();
    while (off < s.size()) {
        const ssize_t n = ::send(fd, s.data() + off, s.size() - off, MSG_NOSIGNAL);
        if (n > 0) {
            off += static_cast<std::size_t>(n);
            continue;
        }
        if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
            if (std::chrono::steady_clock::now() - start > std::chrono::seconds(1)) return;
            pollfd p{fd, POLLOUT, 0};
            ::poll(&p, 1, 50);
            continue;
        }
        return;  // client went away
    }
}

std::string controlRequest(const std::string& path, const std::string& line, double timeout_s) {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
    if (withSocketAddress(path, [&](sockaddr* a, socklen_t l) { return ::connect(fd, a, l); }) !=
        0) {
        const std::string e = std::strerror(errno);
        ::close(fd);
        throw std::runtime_error("no launcher answers at " + path + " (" + e +
                                 "); is the group running? (--run RUNDIR selects the run folder)");
    }
    writeAll(fd, line + "\n");
    ::shutdown(fd, SHUT_WR);
    std::string out;
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
    while (true) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                              deadline - std::chrono::steady_clock::now())
                              .count();
        if (left <= 0) {
            ::close(fd);
            throw std::runtime_error("the launcher at " + path + " did not answer within " +
                                     std::to_string(timeout_s) + " s");
        }
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
        char buf[4096];
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n <= 0) break;
        out.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fd);
    return out;
}

const ProcStatusLine* StatusReply::find(const std::string& name) const {
    for (const auto& p : procs)
        if (p.name == name) return &p;
    return nullptr;
}

StatusReply parseStatus(const std::string& reply) {
    StatusReply r;
    std::istringstream in(reply);
    std::string line;
    if (!std::getline(in, line)) {
        r.error = "empty answer";
        return r;
    }
    if (line != "ok") {
        r.error = line.rfind("error: ", 0) == 0 ? line.substr(7) : line;
        return r;
    }
    r.ok = true;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string x; std::getline(ls, x, '\t');) f.push_back(x);
        if (f.size() < 2) continue;
        if (f[0] == "group")
            r.group = f[1];
        else if (f[0] == "run_dir")
            r.run_dir = f[1];
        else if (f[0] == "lcm_url")
            r.lcm_url = f[1];
        else if (f[0] == "launcher_pid")
            r.launcher_pid = std::atoi(f[1].c_str());
        else if (f[0] == "isolated")
            r.isolated = f[1] == "1";
        else if (f[0] == "shutting_down")
            r.shutting_down = f[1] == "1";
        else if (f[0] == "proc" && f.size() >= 8) {
            ProcStatusLine p;
            p.name = f[1];
            p.state = f[2];
            p.pid = std::atoi(f[3].c_str());
            p.restarts = std::atoi(f[4].c_str());
            p.last_exit = std::atoi(f[5].c_str());
            p.uptime_s = std::atof(f[6].c_str());
            p.desired = f[7];
            r.procs.push_back(p);
        }
    }
    return r;
}

}  // namespace stride::launcher
