#include <gtest/gtest.h>

#include "stride/common/lockstep_barrier.hpp"

using namespace stride::common;

TEST(LockstepBarrier, WaitsForDueParticipantsOnly) {
    LockstepBarrier b({0.1, 2.0});
    EXPECT_TRUE(b.mayAdvance(0));  // nobody registered
    b.onReport("est", -1, 0);      // hello: due now
    b.onReport("ctrl", -1, 0);
    EXPECT_FALSE(b.mayAdvance(0));
    b.onReport("est", 2000, 10);  // ticked at 0, next at 2 ms
    EXPECT_EQ(b.waitingFor(0), std::vector<std::string>{"ctrl"});
    b.onReport("ctrl", 5000, 20);
    EXPECT_TRUE(b.mayAdvance(0));
    EXPECT_TRUE(b.mayAdvance(1000));
    EXPECT_FALSE(b.mayAdvance(2000));  // est due at 2 ms
    EXPECT_EQ(b.waitingFor(5000).size(), 2u);
}

TEST(LockstepBarrier, DropsSilentParticipantAndReadmitsIt) {
    LockstepBarrier b({0.1, 2.0});
    b.onReport("ctrl", 5000, 0);
    b.onReport("est", 2000, 0);
    // At t = 5 ms both are due; est answers, ctrl is dead.
    b.onReport("est", 6000, 100);
    EXPECT_TRUE(b.dropStale(5000, 0, 1'000'000).empty());  // not yet 2 s
    auto dropped = b.dropStale(5000, 0, 2'500'000);
    ASSERT_EQ(dropped, std::vector<std::string>{"ctrl"});
    EXPECT_TRUE(b.mayAdvance(5000));
    b.onReport("ctrl", -1, 3'000'000);  // respawned: hello
    EXPECT_FALSE(b.mayAdvance(5000));
    EXPECT_TRUE(b.shouldResend(0, 200'000));
    EXPECT_FALSE(b.shouldResend(0, 50'000));
}
