#pragma once
// Network isolation for process groups: LCM's UDP multicast confined to a private network
// namespace whose only interface is loopback (multicast on, route 224.0.0.0/4 dev lo).

#include <string>

namespace stride::launcher {

// True when the routing table (/proc/net/route) has a route for 224.0.0.0/4 (or a part of it)
// other than the default route.
bool hasMulticastRoute();

// Moves the calling (single-threaded) process into a new network namespace and sets up loopback
// multicast. Root uses CLONE_NEWNET; other users also get a user namespace (own uid mapped).
// Throws std::runtime_error saying what failed and what to do.
void enterPrivateNetworkNamespace();

// LCM URL check: a udpm URL whose ttl is not 0 could reach other hosts; returns the problem,
// or "" when the URL is safe. (No ttl means LCM's default, 0.)
std::string checkLocalOnlyUrl(const std::string& url);

}  // namespace stride::launcher
