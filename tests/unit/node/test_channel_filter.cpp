// The kernel channel filter for udpm:// (channel_filter.hpp), on real UDP sockets over
// 127.0.0.1 (no multicast needed): which LCM datagrams reach the socket, in which order.

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "stride/node/channel_filter.hpp"

using namespace stride;

namespace {

int udpSocket(uint16_t port) {
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(port);
    EXPECT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    return fd;
}

uint16_t portOf(int fd) {
    sockaddr_in a{};
    socklen_t len = sizeof a;
    getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    return ntohs(a.sin_port);
}

// An LCM short message (LC02): magic, sequence number, channel, NUL, payload.
std::string shortMessage(const std::string& channel, const std::string& payload) {
    return std::string("LC02") + std::string("\0\0\0\x07", 4) + channel + std::string(1, '\0') +
           payload;
}

void send(int to_fd, const std::string& datagram) {
    const int s = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(portOf(to_fd));
    ASSERT_EQ(
        sendto(s, datagram.data(), datagram.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a),
        static_cast<ssize_t>(datagram.size()));
    close(s);
}

// What the socket holds, read up to a sentinel datagram that always passes (no waiting on time).
std::vector<std::string> receivedUpToSentinel(int fd) {
    const std::string sentinel = "SENTINEL";  // not LC02: always passes
    send(fd, sentinel);
    std::vector<std::string> got;
    char buf[70000];
    for (;;) {
        const ssize_t n = recv(fd, buf, sizeof buf, 0);
        if (n < 0) {
            ADD_FAILURE() << "recv failed";
            return got;
        }
        std::string d(buf, static_cast<std::size_t>(n));
        if (d == sentinel) return got;
        got.push_back(d);
    }
}

}  // namespace

TEST(ChannelFilter, PassesExactlyTheSubscribedChannelsInOrderAndEverythingThatIsNotAShortMessage) {
    const std::vector<std::string> subscribed = {"IMU", "SIM_CLOCK", "EST_STATE", "JOINT_CMD"};
    const auto program = node::channelFilterProgram(subscribed);
    ASSERT_TRUE(program.has_value());
    const int fd = udpSocket(0);
    ASSERT_EQ(node::attachChannelFilter(fd, *program), "");

    // Names near the subscribed ones: prefixes, extensions, one byte off at every position.
    std::vector<std::string> others = {
        "IM",       "IMU2",         "I", "SIM_CLOCKS", "EST_STATE_BASELINE", "JOINT_STATE",
        "SIM_CLOC", "LCM_SELF_TES", "X"};
    for (const auto& c : subscribed) {
        for (std::size_t i = 0; i < c.size(); ++i) {
            std::string o = c;
            o[i] = static_cast<char>(o[i] == 'Z' ? 'Y' : o[i] + 1);
            others.push_back(o);
        }
    }
    std::mt19937 rng(17);
    std::vector<std::string> sent, expected;
    const auto add = [&](const std::string& d, bool passes) {
        sent.push_back(d);
        if (passes) expected.push_back(d);
    };
    for (int k = 0; k < 300; ++k) {
        // Payloads of 0..40 bytes: a short datagram must not be dropped by a load past its end.
        const std::string payload(rng() % 41, static_cast<char>('a' + rng() % 26));
        switch (rng() % 6) {
            case 0:
            case 1:
                add(shortMessage(subscribed[rng() % subscribed.size()], payload), true);
                break;
            case 2:
            case 3:
                add(shortMessage(others[rng() % others.size()], payload), false);
                break;
            case 4:  // a fragment of a large message (LC03), or anything else: LCM's to judge
                add(std::string("LC03") + payload, true);
                break;
            default:
                add(payload.substr(0, rng() % 12), true);  // shorter than any header
                break;
        }
    }
    add(shortMessage("LCM_SELF_TEST", "lcm self test"), true);  // LCM's start-up check
    for (const auto& d : sent) send(fd, d);
    EXPECT_EQ(receivedUpToSentinel(fd), expected);
    close(fd);
}

TEST(ChannelFilter, RefusesNamesThatAreNotPlainChannelNames) {
    EXPECT_TRUE(node::channelFilterProgram({}).has_value());
    EXPECT_TRUE(node::channelFilterProgram({"A_b-9"}).has_value());
    EXPECT_TRUE(node::channelFilterProgram({std::string(63, 'C')}).has_value());
    for (const std::string bad : {"", ".*", "IMU|SIM", "A B", "SIM.CLOCK", "X[0]"})
        EXPECT_FALSE(node::channelFilterProgram({"IMU", bad}).has_value()) << bad;
    EXPECT_FALSE(node::channelFilterProgram({std::string(64, 'C')}).has_value());
}

TEST(ChannelFilter, FollowsTheSubscriptionsOnTheOneSocketCreatedDuringTheFirst) {
    // A free port: bind to 0, note it, close.
    const int probe = udpSocket(0);
    const uint16_t port = portOf(probe);
    close(probe);

    node::ChannelFilter f(port);
    f.beforeSubscribe();
    const int fd = udpSocket(port);  // what LCM does inside its first subscribe
    EXPECT_NE(f.afterSubscribe("IMU").find("on"), std::string::npos);
    ASSERT_TRUE(f.active());
    send(fd, shortMessage("IMU", "1"));
    send(fd, shortMessage("SIM_CLOCK", "2"));
    EXPECT_EQ(receivedUpToSentinel(fd), std::vector<std::string>{shortMessage("IMU", "1")});

    f.beforeSubscribe();
    EXPECT_EQ(f.afterSubscribe("SIM_CLOCK"), "");  // the filter follows, nothing to say
    send(fd, shortMessage("SIM_CLOCK", "3"));
    send(fd, shortMessage("SERVO_CMD", "4"));
    EXPECT_EQ(receivedUpToSentinel(fd), std::vector<std::string>{shortMessage("SIM_CLOCK", "3")});

    // A name the filter cannot express: it is taken off and everything passes again.
    EXPECT_NE(f.afterSubscribe("SERVO_.*").find("off"), std::string::npos);
    EXPECT_FALSE(f.active());
    send(fd, shortMessage("SERVO_CMD", "5"));
    EXPECT_EQ(receivedUpToSentinel(fd), std::vector<std::string>{shortMessage("SERVO_CMD", "5")});
    close(fd);

    // Not one new socket during the first subscription: no filter.
    node::ChannelFilter none(port);
    none.beforeSubscribe();
    EXPECT_NE(none.afterSubscribe("IMU").find("0 new"), std::string::npos);
    EXPECT_FALSE(none.active());
    node::ChannelFilter other_provider(std::nullopt);  // memq:// and the like
    other_provider.beforeSubscribe();
    EXPECT_EQ(other_provider.afterSubscribe("IMU"), "");
    EXPECT_FALSE(other_provider.active());
}

TEST(ChannelFilter, UdpmPortOfAnLcmUrl) {
    EXPECT_EQ(node::udpmPort("udpm://239.255.76.67:7667?ttl=0"), 7667);
    EXPECT_EQ(node::udpmPort("udpm://239.255.76.67:7700"), 7700);
    EXPECT_EQ(node::udpmPort("udpm://239.255.76.67"), 7667);
    EXPECT_EQ(node::udpmPort("memq://"), std::nullopt);
    EXPECT_EQ(node::udpmPort("mpudpm://239.255.76.67:7667?ttl=0"), std::nullopt);
    EXPECT_EQ(node::udpmPort("file:///tmp/x.lcmlog"), std::nullopt);
    EXPECT_EQ(node::udpmPort("udpm://239.255.76.67:70000"), std::nullopt);
    EXPECT_EQ(node::udpmPort("udpm://239.255.76.67:x"), std::nullopt);
    const char* saved = std::getenv("LCM_DEFAULT_URL");
    const std::string keep = saved != nullptr ? saved : "";
    setenv("LCM_DEFAULT_URL", "udpm://239.255.76.67:7123?ttl=0", 1);
    EXPECT_EQ(node::udpmPort(""), 7123);
    setenv("LCM_DEFAULT_URL", "memq://", 1);
    EXPECT_EQ(node::udpmPort(""), std::nullopt);
    unsetenv("LCM_DEFAULT_URL");
    EXPECT_EQ(node::udpmPort(""), 7667);
    if (saved != nullptr) setenv("LCM_DEFAULT_URL", keep.c_str(), 1);
}
