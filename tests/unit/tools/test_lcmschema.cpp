// Schema parser, lcm-gen fingerprints and the generic codec, checked against lcm-gen's generated
// C++ for every stride type and for test types with nested, recursive and 2-D members.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <stridetest/node_t.hpp>
#include <stridetest/poly_t.hpp>

#include "all_stride_types.hpp"
#include "random_fields.hpp"
#include "stride/lcmschema/codec.hpp"
#include "stride/lcmschema/schema.hpp"

namespace ls = stride::lcmschema;

namespace {

const ls::Schema& strideSchema() {
    static const ls::Schema s = ls::Schema::loadDirectory(STRIDE_LCM_SCHEMA_DIR);
    return s;
}

const ls::Schema& testSchema() {
    static const ls::Schema s = [] {
        ls::Schema sc;
        for (const auto& dir : {STRIDE_LCM_SCHEMA_DIR, STRIDE_TEST_LCM_DIR}) {
            std::vector<std::filesystem::path> files;
            for (const auto& e : std::filesystem::directory_iterator(dir))
                if (e.path().extension() == ".lcm") files.push_back(e.path());
            for (const auto& f : files) sc.addFile(f);
        }
        sc.resolve();
        return sc;
    }();
    return s;
}

uint64_t firstEightBytes(const std::vector<uint8_t>& b) {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | b.at(i);
    return v;
}

template <typename T>
std::vector<uint8_t> encodeGenerated(const T& msg) {
    std::vector<uint8_t> buf(msg.getEncodedSize());
    EXPECT_EQ(msg.encode(buf.data(), 0, static_cast<int>(buf.size())),
              static_cast<int>(buf.size()));
    return buf;
}

bool sameValue(const ls::Field& a, const ls::Field& b) {
    if (a.value.index() != b.value.index()) return false;
    if (const auto* x = std::get_if<double>(&a.value)) {
        const double y = std::get<double>(b.value);
        return std::memcmp(x, &y, sizeof y) == 0;  // bitwise: -0.0 and inf included
    }
    return a.value == b.value;
}

// Random fields -> our encoder -> lcm-gen decode -> lcm-gen encode must give the same bytes, and
// our decoder must give back the same fields.
template <typename T>
void roundTrip(const ls::Schema& schema, const std::string& name, uint32_t seed) {
    const ls::StructType* type = schema.find(name);
    ASSERT_NE(type, nullptr) << name;
    ls::test::RandomFields gen(schema, seed);
    for (int trial = 0; trial < 25; ++trial) {
        const std::vector<ls::Field> fields = gen.make(*type);
        const std::vector<uint8_t> ours = ls::encode(schema, *type, fields);
        T msg;
        ASSERT_EQ(msg.decode(ours.data(), 0, static_cast<int>(ours.size())),
                  static_cast<int>(ours.size()))
            << name << ": lcm-gen decode rejected our encoding";
        EXPECT_EQ(encodeGenerated(msg), ours) << name << " trial " << trial;
        const ls::Decoded d = ls::decode(schema, ours.data(), ours.size());
        ASSERT_EQ(d.type, type);
        EXPECT_EQ(d.bytes_used, ours.size());
        ASSERT_EQ(d.fields.size(), fields.size()) << name;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            EXPECT_EQ(d.fields[i].name, fields[i].name);
            EXPECT_TRUE(sameValue(d.fields[i], fields[i]))
                << name << "." << fields[i].name << ": " << ls::formatValue(d.fields[i])
                << " != " << ls::formatValue(fields[i]);
        }
    }
}

}  // namespace

TEST(LcmSchema, EveryStrideTypeIsParsed) {
    EXPECT_EQ(strideSchema().types().size(), static_cast<std::size_t>(STRIDE_NUM_LCM_TYPES));
#define X(T) EXPECT_NE(strideSchema().find("stride." #T), nullptr) << #T;
    STRIDE_FOR_EACH_LCM_TYPE(X)
#undef X
}

TEST(LcmSchema, FingerprintsEqualLcmGen){
#define X(T)                                                                            \
    {                                                                                   \
        const ls::StructType* t = strideSchema().find("stride." #T);                    \
        ASSERT_NE(t, nullptr);                                                          \
        EXPECT_EQ(t->fingerprint, static_cast<uint64_t>(stride::T::getHash())) << #T;   \
        EXPECT_EQ(firstEightBytes(encodeGenerated(stride::T{})), t->fingerprint) << #T; \
        EXPECT_EQ(strideSchema().findByFingerprint(t->fingerprint), t) << #T;           \
    }
    STRIDE_FOR_EACH_LCM_TYPE(X)
#undef X
}

TEST(LcmSchema, RoundTripEveryStrideType) {
    uint32_t seed = 1;
#define X(T) roundTrip<stride::T>(strideSchema(), "stride." #T, seed++);
    STRIDE_FOR_EACH_LCM_TYPE(X)
#undef X
}

TEST(LcmSchema, NestedRecursiveAnd2DTypesMatchLcmGen) {
    const ls::Schema& s = testSchema();
    for (const char* n : {"stridetest.point_t", "stridetest.poly_t", "stridetest.node_t"})
        ASSERT_NE(s.find(n), nullptr) << n;
    EXPECT_EQ(s.find("stridetest.poly_t")->fingerprint,
              static_cast<uint64_t>(stridetest::poly_t::getHash()));
    EXPECT_EQ(s.find("stridetest.point_t")->fingerprint,
              static_cast<uint64_t>(stridetest::point_t::getHash()));
    EXPECT_EQ(s.find("stridetest.node_t")->fingerprint,
              static_cast<uint64_t>(stridetest::node_t::getHash()));
    roundTrip<stridetest::point_t>(s, "stridetest.point_t", 7);
    roundTrip<stridetest::poly_t>(s, "stridetest.poly_t", 8);
    roundTrip<stridetest::node_t>(s, "stridetest.node_t", 9);
}

TEST(LcmSchema, FlattenedNames) {
    const ls::Schema& s = testSchema();
    stridetest::poly_t p{};
    p.n = 2;
    p.pts.resize(2);
    p.pts[1].xyz[2] = 4.5;
    p.pts[1].label = "b";
    p.m = 1;
    p.grid.assign(2, std::vector<float>(1));
    p.grid[1][0] = 0.25f;
    p.raw.assign(1, std::vector<uint8_t>(2));
    p.big.assign(2, std::vector<std::vector<int64_t>>(1, std::vector<int64_t>(2)));
    p.big[1][0][1] = -7;
    p.names = {"x"};
    p.cmd.source = "teleop";
    p.tree.num_children = 1;
    p.tree.children.resize(1);
    p.tree.children[0].value = 42;
    const auto bytes = encodeGenerated(p);
    const ls::Decoded d = ls::decode(s, bytes.data(), bytes.size());
    std::map<std::string, std::string> by_name;
    for (const auto& f : d.fields) by_name[f.name] = ls::formatValue(f);
    EXPECT_EQ(by_name.at("pts[1].xyz[2]"), "4.5");
    EXPECT_EQ(by_name.at("pts[1].label"), "b");
    EXPECT_EQ(by_name.at("grid[1][0]"), "0.25");
    EXPECT_EQ(by_name.at("big[1][0][1]"), "-7");
    EXPECT_EQ(by_name.at("names[0]"), "x");
    EXPECT_EQ(by_name.at("cmd.source"), "teleop");
    EXPECT_EQ(by_name.at("tree.children[0].value"), "42");
    EXPECT_EQ(by_name.at("tree.children[0].num_children"), "0");
    EXPECT_EQ(by_name.count("pts[2].label"), 0u);
    EXPECT_EQ(d.fields.front().name, "utime");

    // 2-D array with a variable first dimension, as in step_plan_t.
    stride::step_plan_t sp{};
    sp.num_swing_samples = 2;
    sp.swing_time_s = {0.1, 0.2};
    sp.swing_pos_m = {{1, 2, 3}, {4, 5, 6}};
    const auto b2 = encodeGenerated(sp);
    std::map<std::string, std::string> m2;
    for (const auto& f : ls::decode(strideSchema(), b2.data(), b2.size()).fields)
        m2[f.name] = ls::formatValue(f);
    EXPECT_EQ(m2.at("swing_pos_m[1][2]"), "6");
    EXPECT_EQ(m2.at("swing_time_s[0]"), "0.1");
}

TEST(LcmSchema, Constants) {
    const ls::StructType* t = testSchema().find("stridetest.poly_t");
    ASSERT_NE(t, nullptr);
    ASSERT_EQ(t->constants.size(), 3u);
    EXPECT_EQ(t->constants[1].name, "KIND_B");
    EXPECT_EQ(t->constants[1].value, "-2");
    EXPECT_EQ(t->constants[2].value, "2.5e-3");
    EXPECT_EQ(t->constants[2].type_name, "double");
}

TEST(LcmSchema, ShortNameLookup) {
    EXPECT_EQ(strideSchema().find("imu_t"), strideSchema().find("stride.imu_t"));
    EXPECT_EQ(strideSchema().find("no_such_t"), nullptr);
}

namespace {
std::string parseError(const std::string& src) {
    try {
        ls::Schema s;
        s.addSource(src, "bad.lcm");
        s.resolve();
    } catch (const ls::SchemaError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(LcmSchema, ErrorsNameFileLineAndReason) {
    EXPECT_NE(
        parseError("package p;\nstruct a_t {\n  double x\n}\n").find("bad.lcm:4: expected ';'"),
        std::string::npos)
        << parseError("package p;\nstruct a_t {\n  double x\n}\n");
    EXPECT_NE(parseError("package p;\nstruct a_t {\n  double x[n];\n  int32_t n;\n}\n")
                  .find("bad.lcm:3: array size 'n' is not an integer member declared before"),
              std::string::npos);
    EXPECT_NE(
        parseError("package p;\nstruct a_t {\n  p.zz_t x;\n}\n").find("unknown type 'p.zz_t'"),
        std::string::npos);
    EXPECT_NE(parseError("struct a_t { double x; double x; }").find("duplicate member 'x'"),
              std::string::npos);
    EXPECT_NE(parseError("struct a_t { double x; /* open").find("unterminated"), std::string::npos);
    EXPECT_NE(parseError("struct a_t { string s; double v[s]; }").find("scalar integer"),
              std::string::npos);
    EXPECT_NE(parseError("struct a_t { const string S = 1; }").find("const type"),
              std::string::npos);
    try {
        (void)ls::Schema::loadDirectory("/nonexistent/dir");
        FAIL();
    } catch (const ls::SchemaError& e) {
        EXPECT_NE(std::string(e.what()).find("STRIDE_LCM_SCHEMA_DIR"), std::string::npos);
    }
}

TEST(LcmSchema, DecodeRejectsBadInput) {
    const ls::Schema& s = strideSchema();
    stride::joint_state_t js{};
    js.num_joints = 2;
    js.name = {"a", "b"};
    js.position_rad = {1, 2};
    js.velocity_rad_s = {3, 4};
    js.torque_nm = {5, 6};
    js.command_torque_nm = {7, 8};
    js.torque_saturated = {false, true};
    auto bytes = encodeGenerated(js);
    EXPECT_NO_THROW(ls::decode(s, bytes.data(), bytes.size()));
    for (std::size_t n = 0; n < bytes.size(); ++n)
        EXPECT_THROW(ls::decode(s, bytes.data(), n), ls::DecodeError) << n;
    auto bad = bytes;
    bad[0] ^= 0x40;  // unknown fingerprint
    EXPECT_THROW(ls::decode(s, bad.data(), bad.size()), ls::DecodeError);
    bad = bytes;
    bad[8 + 8] = 0x80;  // num_joints negative
    EXPECT_THROW(ls::decode(s, bad.data(), bad.size()), ls::DecodeError);
    bad = bytes;
    bad[8 + 8] = 0x7f;  // num_joints huge
    EXPECT_THROW(ls::decode(s, bad.data(), bad.size()), ls::DecodeError);
    EXPECT_THROW(ls::decodeAs(s, *s.find("stride.imu_t"), bytes.data(), bytes.size()),
                 ls::DecodeError);
}

TEST(LcmSchema, DefaultDirectoryOverrides) {
    EXPECT_EQ(ls::defaultSchemaDirectory("/x"), std::filesystem::path("/x"));
    setenv("STRIDE_LCM_SCHEMA_DIR", "/from/env", 1);
    EXPECT_EQ(ls::defaultSchemaDirectory(), std::filesystem::path("/from/env"));
    EXPECT_EQ(ls::defaultSchemaDirectory("/x"), std::filesystem::path("/x"));
    unsetenv("STRIDE_LCM_SCHEMA_DIR");
    EXPECT_EQ(ls::defaultSchemaDirectory(), std::filesystem::path(STRIDE_LCM_SCHEMA_DIR));
}

TEST(LcmSchema, JsonStringEscapesQuotesBackslashesAndControlCharacters) {
    EXPECT_EQ(ls::jsonString("IMU"), "\"IMU\"");
    EXPECT_EQ(ls::jsonString("a\"b\\c"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(ls::jsonString(std::string("t\ta\n\x01", 5)), "\"t\\u0009a\\u000a\\u0001\"");
    EXPECT_EQ(ls::jsonString(""), "\"\"");
}
