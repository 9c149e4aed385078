#include "stride/node/channel_filter.hpp"

#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace stride::node {
namespace {

// LCM's short-message datagram as a UDP socket filter sees it (the UDP header first): 8 bytes of
// UDP header, the magic "LC02", a sequence number, the NUL-terminated channel, the payload.
constexpr uint32_t kUdpHeader = 8;
constexpr uint32_t kMagicAt = kUdpHeader;
constexpr uint32_t kChannelAt = kUdpHeader + 8;
constexpr uint32_t kMagicShort = 0x4c433032;   // "LC02", loaded big-endian
constexpr uint32_t kAccept = 0xffffffffu;      // keep the whole datagram
constexpr std::size_t kMaxChannelLength = 63;  // LCM_MAX_CHANNEL_NAME_LENGTH
constexpr const char* kSelfTestChannel = "LCM_SELF_TEST";

bool plainName(const std::string& c) {
    if (c.empty() || c.size() > kMaxChannelLength) return false;
    return std::all_of(c.begin(), c.end(), [](char ch) {
        return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
               ch == '_' || ch == '-';
    });
}

sock_filter stmt(uint16_t code, uint32_t k) {
    return sock_filter{code, 0, 0, k};
}
sock_filter jump(uint16_t code, uint32_t k, uint8_t jt, uint8_t jf) {
    return sock_filter{code, jt, jf, k};
}

// Appends: "if the datagram's channel is `name`, accept it", falling through to what follows
// otherwise. The length check first: a load past the datagram's end would drop it.
void appendChannelTest(std::vector<sock_filter>& p, const std::string& name) {
    std::string bytes = name;
    bytes.push_back('\0');
    struct Load {
        uint16_t size;
        uint32_t at;
        uint32_t value;
    };
    std::vector<Load> loads;
    for (std::size_t off = 0; off < bytes.size();) {
        const std::size_t left = bytes.size() - off;
        const std::size_t n = left >= 4 ? 4 : left >= 2 ? 2 : 1;
        uint32_t v = 0;
        for (std::size_t i = 0; i < n; ++i) v = (v << 8) | static_cast<uint8_t>(bytes[off + i]);
        const uint16_t size = n == 4 ? BPF_W : n == 2 ? BPF_H : BPF_B;
        loads.push_back({size, kChannelAt + static_cast<uint32_t>(off), v});
        off += n;
    }
    // Block: length load, length test, (load, test) per chunk, accept. A failed test jumps past
    // the block's end: from instruction i of a block of size s that is s - i - 1 ahead.
    const std::size_t size = 2 + 2 * loads.size() + 1;
    const auto past_end = [&](std::size_t i) { return static_cast<uint8_t>(size - i - 1); };
    p.push_back(stmt(BPF_LD | BPF_W | BPF_LEN, 0));
    p.push_back(jump(BPF_JMP | BPF_JGE | BPF_K, kChannelAt + static_cast<uint32_t>(bytes.size()), 0,
                     past_end(1)));
    for (std::size_t k = 0; k < loads.size(); ++k) {
        p.push_back(stmt(BPF_LD | loads[k].size | BPF_ABS, loads[k].at));
        p.push_back(jump(BPF_JMP | BPF_JEQ | BPF_K, loads[k].value, 0, past_end(3 + 2 * k)));
    }
    p.push_back(stmt(BPF_RET | BPF_K, kAccept));
}

}  // namespace

std::optional<std::vector<sock_filter>> channelFilterProgram(
    const std::vector<std::string>& channels) {
    for (const auto& c : channels) {
        if (!plainName(c)) return std::nullopt;
    }
    std::vector<sock_filter> p;
    // Shorter than a short message's header, or not a short message: LCM's to judge.
    p.push_back(stmt(BPF_LD | BPF_W | BPF_LEN, 0));
    p.push_back(jump(BPF_JMP | BPF_JGE | BPF_K, kChannelAt, 1, 0));
    p.push_back(stmt(BPF_RET | BPF_K, kAccept));
    p.push_back(stmt(BPF_LD | BPF_W | BPF_ABS, kMagicAt));
    p.push_back(jump(BPF_JMP | BPF_JEQ | BPF_K, kMagicShort, 1, 0));
    p.push_back(stmt(BPF_RET | BPF_K, kAccept));
    std::vector<std::string> names = channels;
    names.push_back(kSelfTestChannel);
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    for (const auto& c : names) appendChannelTest(p, c);
    p.push_back(stmt(BPF_RET | BPF_K, 0));  // a short message on any other channel
    return p;
}

std::string attachChannelFilter(int socket_fd, const std::vector<sock_filter>& program) {
    sock_fprog prog{};
    prog.len = static_cast<unsigned short>(program.size());
    prog.filter = const_cast<sock_filter*>(program.data());
    if (program.size() > BPF_MAXINSNS) return "program too long";
    if (setsockopt(socket_fd, SOL_SOCKET, SO_ATTACH_FILTER, &prog, sizeof prog) != 0)
        return std::strerror(errno);
    return "";
}

std::vector<int> udpSocketsBoundToPort(uint16_t port) {
    std::vector<int> fds;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd", ec)) {
        const std::string name = e.path().filename().string();
        char* end = nullptr;
        const long fd = std::strtol(name.c_str(), &end, 10);
        if (end == name.c_str() || *end != '\0') continue;
        int type = 0;
        socklen_t len = sizeof type;
        if (getsockopt(static_cast<int>(fd), SOL_SOCKET, SO_TYPE, &type, &len) != 0 ||
            type != SOCK_DGRAM)
            continue;
        sockaddr_in addr{};
        len = sizeof addr;
        if (getsockname(static_cast<int>(fd), reinterpret_cast<sockaddr*>(&addr), &len) != 0 ||
            addr.sin_family != AF_INET || ntohs(addr.sin_port) != port)
            continue;
        fds.push_back(static_cast<int>(fd));
    }
    std::sort(fds.begin(), fds.end());
    return fds;
}

std::optional<uint16_t> udpmPort(const std::string& url) {
    std::string u = url;
    if (u.empty()) {
        const char* env = std::getenv("LCM_DEFAULT_URL");
        u = env != nullptr ? env : "";
    }
    if (u.empty()) return 7667;  // LCM's default: udpm://239.255.76.67:7667
    const std::size_t sep = u.find("://");
    if (sep == std::string::npos || u.substr(0, sep) != "udpm") return std::nullopt;
    const std::string network = u.substr(sep + 3, u.find('?', sep + 3) - (sep + 3));
    const std::size_t colon = network.find(':');
    if (colon == std::string::npos) return 7667;
    const std::string digits = network.substr(colon + 1);
    if (digits.empty() || digits.size() > 5 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return std::nullopt;
    const long port = std::strtol(digits.c_str(), nullptr, 10);
    if (port <= 0 || port > 65535) return std::nullopt;
    return static_cast<uint16_t>(port);
}

void ChannelFilter::beforeSubscribe() {
    if (port_ && !located_) before_ = udpSocketsBoundToPort(*port_);
}

std::string ChannelFilter::afterSubscribe(const std::string& channel) {
    if (!port_) return "";
    channels_.push_back(channel);
    std::string said;
    if (!located_) {
        located_ = true;
        // The receive socket LCM created for this subscription: exactly one new one, or the
        // filter stays off (another thread opening sockets meanwhile, a provider that changed).
        std::vector<int> created;
        const auto after = udpSocketsBoundToPort(*port_);
        std::set_difference(after.begin(), after.end(), before_.begin(), before_.end(),
                            std::back_inserter(created));
        if (created.size() != 1)
            return "kernel channel filter off: " + std::to_string(created.size()) +
                   " new LCM receive sockets on port " + std::to_string(*port_);
        fd_ = created.front();
        said = "kernel channel filter on (LCM receive socket fd " + std::to_string(fd_) + ")";
    }
    if (fd_ < 0) return said;
    const auto program = channelFilterProgram(channels_);
    std::string why = program ? attachChannelFilter(fd_, *program)
                              : "channel '" + channel + "' is not a plain name";
    if (!why.empty()) {
        // Everything passes again, as without a filter.
        int unused = 0;  // the kernel wants an int-sized option value even here
        setsockopt(fd_, SOL_SOCKET, SO_DETACH_FILTER, &unused, sizeof unused);
        fd_ = -1;
        return "kernel channel filter off: " + why;
    }
    return said;
}

}  // namespace stride::node
