// common::Side: the one side encoding and its LCM wire form (SIDE_LEFT = 0, SIDE_RIGHT = 1).
#include <gtest/gtest.h>

#include <cstdint>

#include "stride/common/side.hpp"

namespace sc = stride::common;

TEST(Side, OppositeIsAnInvolutionThatSwaps) {
    EXPECT_EQ(sc::opposite(sc::Side::kLeft), sc::Side::kRight);
    EXPECT_EQ(sc::opposite(sc::Side::kRight), sc::Side::kLeft);
    for (sc::Side s : {sc::Side::kLeft, sc::Side::kRight})
        EXPECT_EQ(sc::opposite(sc::opposite(s)), s);
}

TEST(Side, WireValuesAreTheLcmConstants) {
    // The wire convention every log since the first one uses: 0 left, 1 right.
    EXPECT_EQ(sc::toWire(sc::Side::kLeft), 0);
    EXPECT_EQ(sc::toWire(sc::Side::kRight), 1);
    EXPECT_EQ(sc::index(sc::Side::kLeft), 0u);
    EXPECT_EQ(sc::index(sc::Side::kRight), 1u);
    EXPECT_STREQ(sc::name(sc::Side::kLeft), "left");
    EXPECT_STREQ(sc::name(sc::Side::kRight), "right");
}

TEST(Side, FromWireRoundTripsBothSides) {
    for (sc::Side s : {sc::Side::kLeft, sc::Side::kRight}) {
        const sc::SideFromWire r = sc::fromWire(sc::toWire(s));
        EXPECT_TRUE(r.ok);
        EXPECT_EQ(r.side, s);
        EXPECT_STREQ(r.reason, "");
    }
}

TEST(Side, FromWireRejectsEveryOtherInt8WithAReason) {
    int accepted = 0;
    for (int v = INT8_MIN; v <= INT8_MAX; ++v) {
        const sc::SideFromWire r = sc::fromWire(static_cast<std::int8_t>(v));
        if (v == 0 || v == 1) {
            EXPECT_TRUE(r.ok) << v;
            ++accepted;
        } else {
            EXPECT_FALSE(r.ok) << v;
            EXPECT_STRNE(r.reason, "") << v;
        }
    }
    EXPECT_EQ(accepted, 2);
}
