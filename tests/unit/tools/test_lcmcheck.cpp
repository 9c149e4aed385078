// The structural check every decoder runs first (stride/lcmschema/check.hpp) and the safe decode
// built on it (stride/lcmtypes/checked.hpp): zero, negative, huge and off-by-one lengths of
// strings and arrays, nested and recursive arrays, fingerprints, truncation, trailing junk and
// numbers, each shown to be refused without reading past the datagram, where lcm-gen's own
// decoder throws or over-allocates.
#include <gtest/gtest.h>

#include <stride/joint_state_t.hpp>
#include <stride/walk_cmd_t.hpp>
#include <stridetest/node_t.hpp>
#include <stridetest/poly_t.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "all_stride_types.hpp"
#include "random_fields.hpp"
#include "stride/lcmschema/check.hpp"
#include "stride/lcmschema/codec.hpp"
#include "stride/lcmtypes/checked.hpp"

namespace ls = stride::lcmschema;
using Bytes = std::vector<uint8_t>;

namespace {

const ls::Schema& testSchema() {
    static const ls::Schema s = [] {
        ls::Schema sc;
        for (const auto& dir : {STRIDE_LCM_SCHEMA_DIR, STRIDE_TEST_LCM_DIR}) {
            for (const auto& e : std::filesystem::directory_iterator(dir))
                if (e.path().extension() == ".lcm") sc.addFile(e.path());
        }
        sc.resolve();
        return sc;
    }();
    return s;
}

template <typename T>
Bytes encode(const T& msg) {
    Bytes b(msg.getEncodedSize());
    msg.encode(b.data(), 0, static_cast<int>(b.size()));
    return b;
}

void putBE32(Bytes& b, std::size_t at, int32_t v) {
    const auto u = static_cast<uint32_t>(v);
    for (int i = 0; i < 4; ++i) b.at(at + i) = static_cast<uint8_t>(u >> (24 - 8 * i));
}
void putBE16(Bytes& b, std::size_t at, int16_t v) {
    const auto u = static_cast<uint16_t>(v);
    b.at(at) = static_cast<uint8_t>(u >> 8);
    b.at(at + 1) = static_cast<uint8_t>(u);
}
void putDouble(Bytes& b, std::size_t at, double x) {
    uint64_t u;
    std::memcpy(&u, &x, 8);
    for (int i = 0; i < 8; ++i) b.at(at + i) = static_cast<uint8_t>(u >> (56 - 8 * i));
}

// The checker's verdict, on an exact-size heap copy (AddressSanitizer sees any over-read).
template <typename T>
ls::CheckResult check(const Bytes& b) {
    auto copy = std::make_unique<uint8_t[]>(b.size() + (b.empty() ? 1 : 0));
    if (!b.empty()) std::memcpy(copy.get(), b.data(), b.size());
    return testSchema().checker().check(static_cast<uint64_t>(T::getHash()), copy.get(), b.size());
}

// Offsets of the slots of a given role, as the walk reports them.
std::vector<std::size_t> slots(uint64_t fp, const Bytes& b, ls::SlotRole role) {
    std::vector<std::size_t> out;
    testSchema().checker().walk(fp, b.data(), b.size(), [&](const ls::Slot& s) {
        if (s.role == role) out.push_back(s.offset);
    });
    return out;
}

stride::joint_state_t jointState(int n) {
    stride::joint_state_t m{};
    m.utime = 123;
    m.num_joints = n;
    for (int i = 0; i < n; ++i) {
        m.name.push_back("joint_" + std::to_string(i));
        m.position_rad.push_back(0.1 * i);
        m.velocity_rad_s.push_back(-0.2 * i);
        m.torque_nm.push_back(0.5);
        m.command_torque_nm.push_back(0.0);
        m.torque_saturated.push_back(false);
    }
    m.battery_voltage_v = 15.0;
    return m;
}

// joint_state_t: fingerprint 8, utime 8, num_joints 4 at byte 16, then name[0]'s length at 20.
constexpr std::size_t kNumJoints = 16;
constexpr std::size_t kFirstName = 20;

}  // namespace

TEST(LcmCheck, EveryStrideTypeWithRandomFinitePassesAndDecodes) {
    uint32_t seed = 3;
#define X(T)                                                                               \
    {                                                                                      \
        const ls::StructType* t = testSchema().find("stride." #T);                         \
        ls::test::RandomFields gen(testSchema(), seed++);                                  \
        for (int k = 0; k < 20; ++k) {                                                     \
            auto fields = gen.make(*t);                                                    \
            for (auto& f : fields)                                                         \
                if (auto* d = std::get_if<double>(&f.value); d && !std::isfinite(*d))      \
                    *d = 1.5;                                                              \
                else if (d && std::fabs(*d) > ls::kMaxMagnitude)                           \
                    *d = -2.5;                                                             \
            const Bytes b = ls::encode(testSchema(), *t, fields);                          \
            const auto r = check<stride::T>(b);                                            \
            EXPECT_TRUE(r.ok()) << #T << ": " << r.describe();                             \
            stride::T msg;                                                                 \
            EXPECT_TRUE(stride::lcmtypes::safeDecode(b.data(), b.size(), msg).ok()) << #T; \
        }                                                                                  \
    }
    STRIDE_FOR_EACH_LCM_TYPE(X)
#undef X
}

TEST(LcmCheck, BuiltInSchemaHasEveryStrideType) {
    EXPECT_EQ(stride::lcmtypes::schema().types().size(),
              static_cast<std::size_t>(STRIDE_NUM_LCM_TYPES));
#define X(T) EXPECT_TRUE(stride::lcmtypes::schema().checker().knows(stride::T::getHash())) << #T;
    STRIDE_FOR_EACH_LCM_TYPE(X)
#undef X
}

TEST(LcmCheck, StringLengthZeroNegativeHugeAndOffByOneAreMalformed) {
    const Bytes good = encode(jointState(3));
    ASSERT_TRUE(check<stride::joint_state_t>(good).ok());
    // name[0] is "joint_0": length 8 with the NUL.
    const std::vector<std::pair<int32_t, const char*>> cases = {
        {0, "string length < 1"},
        {-1, "string length < 1"},
        {std::numeric_limits<int32_t>::min(), "string length < 1"},
        {std::numeric_limits<int32_t>::max(), "string longer than the bytes left"},
        {static_cast<int32_t>(good.size()), "string longer than the bytes left"},
        {7, "string not NUL-terminated"},  // one short: ends on the '0'
    };
    for (const auto& [len, problem] : cases) {
        Bytes b = good;
        putBE32(b, kFirstName, len);
        const auto r = check<stride::joint_state_t>(b);
        EXPECT_EQ(r.verdict, ls::Verdict::Malformed) << len;
        EXPECT_STREQ(r.problem, problem) << len;
        EXPECT_EQ(r.member, "name") << len;
        stride::joint_state_t m;
        const auto st = stride::lcmtypes::safeDecode(b.data(), b.size(), m);
        EXPECT_EQ(st.reason, "malformed") << len << ": " << st.detail;
    }
    // lcm-gen's decoder on the zero length: std::string::assign(p, -1) throws (the crash of
    // issue 13), which is why the check must come first.
    Bytes zero = good;
    putBE32(zero, kFirstName, 0);
    stride::joint_state_t raw;
    EXPECT_ANY_THROW(raw.decode(zero.data(), 0, static_cast<int>(zero.size())));
}

TEST(LcmCheck, OffByOneLongStringEndingOnAZeroByteIsCaughtLater) {
    // walk_cmd_t's only string is its last member: one byte longer runs past the datagram.
    stride::walk_cmd_t w{};
    w.source = "teleop";
    Bytes b = encode(w);
    const std::size_t at = slots(stride::walk_cmd_t::getHash(), b, ls::SlotRole::StringLength)[0];
    putBE32(b, at, 8);
    EXPECT_STREQ(check<stride::walk_cmd_t>(b).problem, "string longer than the bytes left");
    // joint_state_t: name[0] one longer ends on the first byte of name[1]'s length (0 for short
    // names): the NUL test passes, everything after is shifted and the walk fails further on.
    Bytes j = encode(jointState(3));
    putBE32(j, kFirstName, 9);
    EXPECT_EQ(check<stride::joint_state_t>(j).verdict, ls::Verdict::Malformed);
}

TEST(LcmCheck, ArraySizeZeroNegativeHugeAndOffByOne) {
    // Zero joints, encoded as such, is a valid (empty) message.
    EXPECT_TRUE(check<stride::joint_state_t>(encode(jointState(0))).ok());
    const Bytes good = encode(jointState(4));
    for (const int32_t n : {0, 3, 5, -1, std::numeric_limits<int32_t>::min(),
                            std::numeric_limits<int32_t>::max(), 1 << 20}) {
        Bytes b = good;
        putBE32(b, kNumJoints, n);
        const auto r = check<stride::joint_state_t>(b);
        EXPECT_EQ(r.verdict, ls::Verdict::Malformed) << n << ": " << r.describe();
        stride::joint_state_t m;
        EXPECT_EQ(stride::lcmtypes::safeDecode(b.data(), b.size(), m).reason, "malformed") << n;
    }
    Bytes neg = good;
    putBE32(neg, kNumJoints, -1);
    EXPECT_STREQ(check<stride::joint_state_t>(neg).problem, "negative array size");
    Bytes huge = good;
    putBE32(huge, kNumJoints, std::numeric_limits<int32_t>::max());
    EXPECT_STREQ(check<stride::joint_state_t>(huge).problem, "array larger than the bytes left");
    // One fewer: every array ends early and the message leaves bytes over.
    Bytes fewer = good;
    putBE32(fewer, kNumJoints, 3);
    EXPECT_STREQ(check<stride::joint_state_t>(fewer).problem, "trailing bytes");
}

TEST(LcmCheck, NestedAndMultiDimensionalArrays) {
    stridetest::poly_t p{};
    p.n = 2;
    p.pts.resize(2);
    p.pts[0].label = "a";
    p.pts[1].label = "bc";
    p.m = 3;
    p.grid.assign(2, std::vector<float>(3, 0.5f));
    p.raw.assign(3, std::vector<uint8_t>(2, 1));
    p.big.assign(2, std::vector<std::vector<int64_t>>(3, std::vector<int64_t>(2, 7)));
    p.names = {"x", "y", "z"};
    p.cmd.source = "s";
    const Bytes good = encode(p);
    const uint64_t fp = stridetest::poly_t::getHash();
    ASSERT_TRUE(check<stridetest::poly_t>(good).ok()) << check<stridetest::poly_t>(good).describe();
    // n (int16 at byte 16) sizes pts[n] (structs with a string) and big[n][m][2].
    for (const int16_t n : {int16_t{-1}, int16_t{3}, int16_t{1}, int16_t{32767}}) {
        Bytes b = good;
        putBE16(b, 16, n);
        EXPECT_EQ(check<stridetest::poly_t>(b).verdict, ls::Verdict::Malformed) << n;
    }
    // A string inside a struct inside an array: pts[1].label's length.
    const auto lengths = slots(fp, good, ls::SlotRole::StringLength);
    ASSERT_GE(lengths.size(), 2u);
    for (const int32_t len : {0, -5, 1 << 30, 2, 4}) {
        Bytes b = good;
        putBE32(b, lengths[1], len);
        const auto r = check<stridetest::poly_t>(b);
        EXPECT_EQ(r.verdict, ls::Verdict::Malformed) << len;
        EXPECT_EQ(r.member, "label") << len;
    }
    // m (int8) sizes grid[2][m], raw[m][2], big[n][m][2] and names[m]: negative and huge. The
    // walk reports the size members n and m (and tree.num_children) as array sizes.
    const auto sizes = slots(fp, good, ls::SlotRole::ArraySize);
    ASSERT_EQ(sizes.size(), 3u);
    EXPECT_EQ(sizes[0], 16u);
    const std::size_t m_at = sizes[1];
    ASSERT_EQ(good[m_at], 3);
    for (const int v : {-128, -1, 127, 4, 2}) {
        Bytes b = good;
        b[m_at] = static_cast<uint8_t>(v);
        EXPECT_EQ(check<stridetest::poly_t>(b).verdict, ls::Verdict::Malformed) << v;
    }
}

TEST(LcmCheck, RecursiveTypeHugeAndDeepChildren) {
    stridetest::node_t root{};
    root.num_children = 1;
    root.children.resize(1);
    root.children[0].num_children = 0;
    const Bytes good = encode(root);
    EXPECT_TRUE(check<stridetest::node_t>(good).ok());
    for (const int32_t n : {-1, 2, 1 << 28}) {
        Bytes b = good;
        putBE32(b, 12, n);  // root.num_children
        EXPECT_EQ(check<stridetest::node_t>(b).verdict, ls::Verdict::Malformed) << n;
    }
    // A chain 40 deep: refused (nesting limit), never a stack overflow.
    Bytes deep(8);
    const auto fp = static_cast<uint64_t>(stridetest::node_t::getHash());
    for (int i = 0; i < 8; ++i) deep[i] = static_cast<uint8_t>(fp >> (56 - 8 * i));
    for (int level = 0; level < 40; ++level) {
        for (int k = 0; k < 4; ++k) deep.push_back(0);  // value
        for (int k = 0; k < 3; ++k) deep.push_back(0);
        deep.push_back(level + 1 < 40 ? 1 : 0);  // num_children
    }
    EXPECT_STREQ(check<stridetest::node_t>(deep).problem, "nesting too deep");
}

TEST(LcmCheck, FingerprintTruncationAndTrailingJunk) {
    const Bytes good = encode(jointState(2));
    for (std::size_t n = 0; n < good.size(); ++n) {
        const Bytes cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
        EXPECT_EQ(check<stride::joint_state_t>(cut).verdict, ls::Verdict::Malformed) << n;
        stride::joint_state_t m;
        EXPECT_EQ(stride::lcmtypes::safeDecode(cut.data(), cut.size(), m).reason, "malformed");
    }
    Bytes junk = good;
    junk.push_back(0);
    EXPECT_STREQ(check<stride::joint_state_t>(junk).problem, "trailing bytes");
    Bytes fp = good;
    fp[3] ^= 0x10;
    EXPECT_STREQ(check<stride::joint_state_t>(fp).problem, "fingerprint is not the type's");
    // Another type's message on the channel.
    stride::walk_cmd_t w{};
    EXPECT_EQ(check<stride::joint_state_t>(encode(w)).verdict, ls::Verdict::Malformed);
}

TEST(LcmCheck, NumbersNotFiniteOrHugeAfterStructure) {
    const Bytes good = encode(jointState(2));
    // battery_voltage_v: the only double outside an array, after name, position, velocity and
    // torque (2 joints each) and before mode, command_torque_nm and torque_saturated.
    std::vector<std::size_t> doubles;
    testSchema().checker().walk(stride::joint_state_t::getHash(), good.data(), good.size(),
                                [&](const ls::Slot& s) {
                                    if (s.role == ls::SlotRole::Value && s.kind == ls::Kind::Double)
                                        doubles.push_back(s.offset);
                                });
    ASSERT_EQ(doubles.size(), 9u);
    const std::size_t at = doubles[6];
    for (const double x :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()}) {
        Bytes b = good;
        putDouble(b, at, x);
        EXPECT_EQ(check<stride::joint_state_t>(b).verdict, ls::Verdict::NotFinite) << x;
        stride::joint_state_t m;
        EXPECT_EQ(stride::lcmtypes::safeDecode(b.data(), b.size(), m).reason, "nan");
    }
    for (const double x : {1e300, -std::numeric_limits<double>::max(), ls::kMaxMagnitude * 1.5}) {
        Bytes b = good;
        putDouble(b, at, x);
        EXPECT_EQ(check<stride::joint_state_t>(b).verdict, ls::Verdict::Huge) << x;
    }
    Bytes edge = good;
    putDouble(edge, at, ls::kMaxMagnitude);
    EXPECT_TRUE(check<stride::joint_state_t>(edge).ok());
    // Structure wins: a NaN and then trailing junk is malformed.
    Bytes both = good;
    putDouble(both, at, std::numeric_limits<double>::quiet_NaN());
    both.push_back(1);
    EXPECT_EQ(check<stride::joint_state_t>(both).verdict, ls::Verdict::Malformed);
    // A float field (poly_t.grid).
    stridetest::poly_t p{};
    p.n = 1;
    p.pts.resize(1);
    p.big.assign(1, std::vector<std::vector<int64_t>>(1, std::vector<int64_t>(2, 0)));
    p.m = 1;
    p.grid = {{std::numeric_limits<float>::quiet_NaN()}, {1.0f}};
    p.raw.assign(1, std::vector<uint8_t>(2, 0));
    p.names = {"n"};
    EXPECT_EQ(check<stridetest::poly_t>(encode(p)).verdict, ls::Verdict::NotFinite);
}

TEST(LcmCheck, RandomMutationsNeverThrowAndDecodedOnlyWhenPassing) {
    // Bit flips, byte overwrites, cuts and appends of a real-shaped message: whatever the bytes,
    // safeDecode returns a status (AddressSanitizer build: and reads nothing outside them).
    std::mt19937 rng(11);
    const Bytes good = encode(jointState(18));
    int passed = 0;
    for (int k = 0; k < 20000; ++k) {
        Bytes b = good;
        switch (k % 4) {
            case 0:
                b[rng() % b.size()] ^= static_cast<uint8_t>(1u << (rng() % 8));
                break;
            case 1:
                b[8 + rng() % (b.size() - 8)] = static_cast<uint8_t>(rng());
                break;
            case 2:
                b.resize(rng() % b.size());
                break;
            case 3:
                for (unsigned n = 1 + rng() % 16; n > 0; --n)
                    b.push_back(static_cast<uint8_t>(rng()));
                break;
        }
        stride::joint_state_t m;
        const auto st = stride::lcmtypes::safeDecode(b.data(), b.size(), m);
        if (st.ok()) {
            ++passed;
            EXPECT_EQ(static_cast<int>(m.name.size()), m.num_joints);
            EXPECT_EQ(static_cast<int>(m.position_rad.size()), m.num_joints);
        }
    }
    EXPECT_GT(passed, 0);  // flips inside values mostly leave a valid message
}
