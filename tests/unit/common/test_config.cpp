#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../temp_dir.hpp"
#include "stride/common/config.hpp"

using stride::common::Config;
using stride::common::ConfigError;

namespace {
std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(Config, ReadsTypedValuesAndDefaults) {
    auto c = Config::fromString("rate_hz: 200\nname: x\nsub: {gain: 1.5}\n", "f.yaml");
    EXPECT_EQ(c.get<int>("rate_hz"), 200);
    EXPECT_EQ(c.get<std::string>("name"), "x");
    EXPECT_DOUBLE_EQ(c.get<double>("missing", 3.0), 3.0);
    EXPECT_DOUBLE_EQ(c.section("sub").get<double>("gain"), 1.5);
    EXPECT_NO_THROW(c.finish());
}

TEST(Config, UnknownKeyIsRejectedWithFileAndPath) {
    auto c = Config::fromString("rate_hz: 200\nsub: {gain: 1.5, gian: 2}\n", "robot.yaml");
    c.get<int>("rate_hz");
    c.section("sub").get<double>("gain");
    const std::string msg = errorOf([&] { c.finish(); });
    EXPECT_NE(msg.find("robot.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("sub.gian"), std::string::npos) << msg;
}

TEST(Config, WrongTypeAndRangeNameKeyAndReason) {
    auto c = Config::fromString("rate_hz: fast\ngain: 7\n", "g.yaml");
    std::string msg = errorOf([&] { c.get<double>("rate_hz"); });
    EXPECT_NE(msg.find("g.yaml: key 'rate_hz'"), std::string::npos) << msg;
    msg = errorOf([&] { c.getInRange("gain", 0.0, 1.0); });
    EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
    msg = errorOf([&] { c.get<double>("absent"); });
    EXPECT_NE(msg.find("missing required key"), std::string::npos) << msg;
}

TEST(Config, NonFiniteAndWrongVectorSizeRejected) {
    auto c = Config::fromString("x: .nan\nv: [1, 2]\n", "v.yaml");
    EXPECT_NE(errorOf([&] { c.get<double>("x"); }).find("finite"), std::string::npos);
    EXPECT_NE(errorOf([&] { c.getVector("v", 3, {}); }).find("expected 3"), std::string::npos);
}

TEST(Config, SyntaxErrorAndMissingFile) {
    EXPECT_NE(errorOf([] { Config::fromString("a: [1, 2\n", "bad.yaml"); }).find("bad.yaml"),
              std::string::npos);
    EXPECT_NE(errorOf([] { Config::loadFile("/nonexistent/x.yaml"); }).find("cannot open"),
              std::string::npos);
}

TEST(Config, ResolvedDumpHoldsDefaultsAndFileValues) {
    auto c = Config::fromString("a: 1\ns: {b: 2}\n", "r.yaml");
    c.get<int>("a");
    c.section("s").get<int>("b");
    c.section("s").get<double>("default_used", 0.5);
    auto back = Config::fromString(c.dumpResolved());
    EXPECT_EQ(back.get<int>("a"), 1);
    EXPECT_EQ(back.section("s").get<int>("b"), 2);
    EXPECT_DOUBLE_EQ(back.section("s").get<double>("default_used"), 0.5);
}

TEST(Config, SectionListItemsAreChecked) {
    auto c =
        Config::fromString("events:\n  - {t: 1, walk: {vx: 1}}\n  - {t: 2, typo: 3}\n", "s.yaml");
    auto items = c.sectionList("events");
    ASSERT_EQ(items.size(), 2u);
    EXPECT_DOUBLE_EQ(items[0].get<double>("t"), 1.0);
    items[0].section("walk").get<double>("vx");
    items[1].get<double>("t");
    const std::string msg = errorOf([&] { c.finish(); });
    EXPECT_NE(msg.find("events[1].typo"), std::string::npos) << msg;
}

TEST(Config, OverlaysMergeSectionsAndReplaceValues) {
    const stride::test_util::TempDir tmp("config_overlay");
    const std::filesystem::path dir = tmp.str();
    const std::string base = (dir / "base.yaml").string(), over = (dir / "over.yaml").string(),
                      bad = (dir / "bad.yaml").string();
    std::ofstream(base) << "p:\n  rate_hz: 200\n  fb: {enabled: false, gain: 1.5}\n"
                           "  list: [1, 2, 3]\nq: {x: 1}\n";
    std::ofstream(over) << "p:\n  fb: {enabled: true}\n  list: [4]\n  added: 7\n";
    std::ofstream(bad) << "p:\n  rate_hz: {hz: 1}\n";

    auto c = Config::loadFiles(base, {over});
    const auto p = c.section("p");
    EXPECT_EQ(p.get<int>("rate_hz"), 200);                            // untouched
    EXPECT_TRUE(p.section("fb").get<bool>("enabled"));                // overlaid
    EXPECT_DOUBLE_EQ(p.section("fb").get<double>("gain"), 1.5);       // kept beside it
    EXPECT_EQ(p.getVector("list", 1, {}), std::vector<double>{4.0});  // lists replaced whole
    EXPECT_EQ(p.get<int>("added"), 7);
    EXPECT_EQ(c.section("q").get<int>("x"), 1);
    EXPECT_NO_THROW(c.finish());
    EXPECT_EQ(c.file(), base + " + " + over);

    // No overlay: the base alone, named as such.
    EXPECT_EQ(Config::loadFiles(base, {}).file(), base);
    // A value over a section is refused, naming the overlay and the key.
    std::string msg = errorOf([&] { Config::loadFiles(base, {bad}); });
    EXPECT_NE(msg.find("bad.yaml: key 'p.rate_hz'"), std::string::npos) << msg;
    // A misspelt overlay key fails finish() like any unknown key.
    std::ofstream(bad) << "p:\n  fb: {enabeld: true}\n";
    auto typo = Config::loadFiles(base, {bad});
    typo.section("p").section("fb").get<bool>("enabled");
    typo.section("p").section("fb").get<double>("gain");
    msg = errorOf([&] { typo.finish(); });
    EXPECT_NE(msg.find("fb.enabeld"), std::string::npos) << msg;
    msg = errorOf([&] { Config::loadFiles(base, {(dir / "missing.yaml").string()}); });
    EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}
