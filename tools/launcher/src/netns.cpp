#include "stride/launcher/netns.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <net/if.h>
#include <net/route.h>
#include <netinet/in.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

namespace stride::launcher {

bool hasMulticastRoute() {
    std::ifstream f("/proc/net/route");
    std::string line;
    std::getline(f, line);  // header
    while (std::getline(f, line)) {
        std::istringstream in(line);
        std::string iface, dst_hex, gw_hex, flags;
        int refcnt, use, metric;
        std::string mask_hex;
        if (!(in >> iface >> dst_hex >> gw_hex >> flags >> refcnt >> use >> metric >> mask_hex))
            continue;
        // The file prints the addresses as raw (network order) 32-bit words.
        const uint32_t dst = ntohl(static_cast<uint32_t>(std::stoul(dst_hex, nullptr, 16)));
        const uint32_t mask = ntohl(static_cast<uint32_t>(std::stoul(mask_hex, nullptr, 16)));
        if (mask == 0) continue;  // the default route is not a multicast route
        if ((0xE0000000u & mask) == (dst & mask) || (dst & 0xF0000000u) == 0xE0000000u) return true;
    }
    return false;
}

namespace {

void writeFile(const std::string& path, const std::string& text) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0 || ::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
        const std::string e = std::strerror(errno);
        if (fd >= 0) ::close(fd);
        throw std::runtime_error("cannot write " + path + ": " + e);
    }
    ::close(fd);
}

}  // namespace

void enterPrivateNetworkNamespace() {
    const uid_t uid = geteuid();
    const gid_t gid = getegid();
    if (uid == 0) {
        if (unshare(CLONE_NEWNET) != 0)
            throw std::runtime_error(std::string("unshare(CLONE_NEWNET) failed: ") +
                                     std::strerror(errno) +
                                     " (a container may need CAP_SYS_ADMIN; or run without "
                                     "--isolated on a host whose loopback has a multicast route)");
    } else {
        if (unshare(CLONE_NEWUSER | CLONE_NEWNET) != 0)
            throw std::runtime_error(std::string("unshare(CLONE_NEWUSER|CLONE_NEWNET) failed: ") +
                                     std::strerror(errno) +
                                     " (unprivileged user namespaces disabled? run as root, or "
                                     "without --isolated after: sudo ip link set lo multicast on; "
                                     "sudo ip route add 224.0.0.0/4 dev lo)");
        writeFile("/proc/self/setgroups", "deny");
        writeFile("/proc/self/uid_map", std::to_string(uid) + " " + std::to_string(uid) + " 1");
        writeFile("/proc/self/gid_map", std::to_string(gid) + " " + std::to_string(gid) + " 1");
    }
    // ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo
    const int s = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (s < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, "lo", IFNAMSIZ - 1);
    if (ioctl(s, SIOCGIFFLAGS, &ifr) != 0) {
        ::close(s);
        throw std::runtime_error(std::string("SIOCGIFFLAGS lo: ") + std::strerror(errno));
    }
    ifr.ifr_flags = static_cast<short>(ifr.ifr_flags | IFF_UP | IFF_MULTICAST);
    if (ioctl(s, SIOCSIFFLAGS, &ifr) != 0) {
        ::close(s);
        throw std::runtime_error(std::string("cannot bring lo up with multicast: ") +
                                 std::strerror(errno));
    }
    rtentry rt{};
    auto* dst = reinterpret_cast<sockaddr_in*>(&rt.rt_dst);
    dst->sin_family = AF_INET;
    dst->sin_addr.s_addr = htonl(0xE0000000u);
    auto* mask = reinterpret_cast<sockaddr_in*>(&rt.rt_genmask);
    mask->sin_family = AF_INET;
    mask->sin_addr.s_addr = htonl(0xF0000000u);
    reinterpret_cast<sockaddr_in*>(&rt.rt_gateway)->sin_family = AF_INET;
    rt.rt_flags = RTF_UP;
    char dev[] = "lo";
    rt.rt_dev = dev;
    if (ioctl(s, SIOCADDRT, &rt) != 0 && errno != EEXIST) {
        const std::string e = std::strerror(errno);
        ::close(s);
        throw std::runtime_error("cannot add the route 224.0.0.0/4 dev lo: " + e);
    }
    ::close(s);
}

std::string checkLocalOnlyUrl(const std::string& url) {
    if (url.rfind("udpm://", 0) != 0) return "";
    static const std::regex ttl_re("[?&]ttl=([0-9]+)");
    std::smatch m;
    if (!std::regex_search(url, m, ttl_re)) return "";
    if (std::stoi(m[1]) == 0) return "";
    return "LCM URL " + url + " has ttl=" + m[1].str() +
           ": multicast could leave this host; use ttl=0, or --isolated (private network "
           "namespace)";
}

}  // namespace stride::launcher
