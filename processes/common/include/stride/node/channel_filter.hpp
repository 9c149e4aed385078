#pragma once
// Kernel-side channel filter for LCM's udpm:// provider (issue 17, item 2: the multi-process
// lockstep's cost is moving datagrams).
//
// udpm multicasts every datagram to every LCM socket of the group, and each process's LCM receive
// thread wakes, reads it, and only then drops one on a channel the process does not subscribe to:
// with ~10 datagrams per simulated ms and 8 sockets, most wake-ups of a lockstep group are for
// nothing. A classic BPF socket filter (SO_ATTACH_FILTER) on the process's LCM receive socket
// drops those in the kernel, before any wake-up. Unlike LCM's multi-port provider (mpudpm://,
// which hashes channels to several sockets and so loses the order between channels that
// lockstep's determinism rests on, tools/bench/README.md) the process keeps its ONE socket: what
// it receives arrives in the same order as before, minus what LCM would have dropped unread.
// lcm-logger, lcm-spy and lcm-logplayer do not use it and still see every channel.
//
// What passes: every datagram that is not an LCM short message (magic "LC02": fragments of large
// messages, anything malformed — LCM judges those itself), and every short message on one of the
// subscribed channels (exact names) or LCM's own self test channel.

#include <linux/filter.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace stride::node {

// The classic BPF program for these channels; nullopt (no filter: everything passes) if a name is
// not a plain channel name (Node subscribes by exact name; LCM would read others as a regex) or
// longer than LCM's 63 characters.
std::optional<std::vector<sock_filter>> channelFilterProgram(
    const std::vector<std::string>& channels);

// Attaches (or replaces) the socket's filter; "" or why the kernel refused.
std::string attachChannelFilter(int socket_fd, const std::vector<sock_filter>& program);

// The UDP sockets of this process bound to `port` (from /proc/self/fd).
std::vector<int> udpSocketsBoundToPort(uint16_t port);

// The port an LCM URL receives on when it is udpm:// ("" = $LCM_DEFAULT_URL, else LCM's default
// udpm://239.255.76.67:7667); nullopt for any other provider (memq://, file://, mpudpm://, ...).
std::optional<uint16_t> udpmPort(const std::string& url);

// One Node's filter: finds the receive socket its own LCM created (the UDP socket bound to the
// port that appeared while the Node made its first subscription) and keeps the filter in step
// with the channels subscribed since.
class ChannelFilter {
  public:
    explicit ChannelFilter(std::optional<uint16_t> port) : port_(port) {}
    // Call before and after every subscription on the Node's LCM. Returns a line worth printing
    // when the filter's state changed (attached, or given up and why), else "".
    void beforeSubscribe();
    std::string afterSubscribe(const std::string& channel);
    bool active() const { return fd_ >= 0; }
    const std::vector<std::string>& channels() const { return channels_; }

  private:
    std::optional<uint16_t> port_;  // nullopt: not udpm, nothing to filter
    bool located_ = false;          // the first subscription has been looked at
    std::vector<int> before_;
    int fd_ = -1;
    std::vector<std::string> channels_;
};

}  // namespace stride::node
