#include <gtest/gtest.h>

#include "stride/common/params.hpp"

using stride::common::Config;
using stride::common::ConfigError;
using stride::common::paramTable;
using stride::common::readParams;

namespace {

struct InnerParams {
    double gain = 0.5;
    template <class V>
    void describe(V& v) {
        v.param("gain", gain, {0.0, 1.0}, "1", "a gain");
    }
};

struct OuterParams {
    double com_height_m = 0.45;
    int horizon_steps = 3;
    bool enabled = true;
    std::string mode = "zmp";
    std::vector<double> offset_m = {0.0, 0.1};
    InnerParams inner;
    template <class V>
    void describe(V& v) {
        v.param("com_height_m", com_height_m, {0.1, 2.0}, "m", "CoM height");
        v.param("horizon_steps", horizon_steps, {1, 10}, "steps", "preview length");
        v.flag("enabled", enabled, "use it");
        v.text("mode", mode, "which law");
        v.vector("offset_m", offset_m, {-1.0, 1.0}, "m", "x, y offset");
        v.section("inner", inner);
    }
};

}  // namespace

TEST(Params, DefaultsComeFromTheStructAndFileValuesOverrideThem) {
    const auto none = readParams<OuterParams>(Config::fromString("{}"));
    EXPECT_DOUBLE_EQ(none.com_height_m, 0.45);
    EXPECT_EQ(none.horizon_steps, 3);
    EXPECT_DOUBLE_EQ(none.inner.gain, 0.5);

    auto c = Config::fromString(
        "com_height_m: 0.8\nhorizon_steps: 5\nenabled: false\nmode: pd\noffset_m: [0.2, -0.2]\n"
        "inner: {gain: 0.9}\n");
    const auto p = readParams<OuterParams>(c);
    EXPECT_DOUBLE_EQ(p.com_height_m, 0.8);
    EXPECT_EQ(p.horizon_steps, 5);
    EXPECT_FALSE(p.enabled);
    EXPECT_EQ(p.mode, "pd");
    EXPECT_DOUBLE_EQ(p.offset_m[1], -0.2);
    EXPECT_DOUBLE_EQ(p.inner.gain, 0.9);
    EXPECT_NO_THROW(c.finish());
}

TEST(Params, RangesTypesAndMisspeltKeysAreRefusedWithTheKeyNamed) {
    auto err = [](const std::string& yaml) {
        try {
            auto c = Config::fromString(yaml, "f.yaml");
            readParams<OuterParams>(c);
            c.finish();
        } catch (const ConfigError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(err("com_height_m: 3.0\n").find("com_height_m"), std::string::npos);
    EXPECT_NE(err("horizon_steps: 2.5\n").find("integer"), std::string::npos);
    EXPECT_NE(err("offset_m: [0.0]\n").find("offset_m"), std::string::npos);
    EXPECT_NE(err("offset_m: [0.0, 4.0]\n").find("out of range"), std::string::npos);
    EXPECT_NE(err("inner: {gain: -1}\n").find("inner.gain"), std::string::npos);
    EXPECT_NE(err("com_hieght_m: 0.5\n").find("com_hieght_m"), std::string::npos);
    EXPECT_EQ(err("com_height_m: 0.5\n"), "");
}

TEST(Params, TheTableListsEveryParameterWithDefaultRangeUnitAndDoc) {
    const auto t = paramTable<OuterParams>();
    ASSERT_EQ(t.size(), 6u);
    EXPECT_EQ(t[0].name, "com_height_m");
    EXPECT_EQ(t[0].default_value, "0.45");
    EXPECT_DOUBLE_EQ(t[0].hi, 2.0);
    EXPECT_EQ(t[0].unit, "m");
    EXPECT_EQ(t[4].default_value, "[0, 0.1]");
    EXPECT_EQ(t[5].name, "inner.gain");
    EXPECT_EQ(t[5].doc, "a gain");
}

namespace {

enum class Law { kZmp, kPd, kHold };

struct ChoiceParams {
    Law law = Law::kPd;
    template <class V>
    void describe(V& v) {
        v.choice("law", law, {{"zmp", Law::kZmp}, {"pd", Law::kPd}, {"hold", Law::kHold}},
                 "which law");
    }
};

}  // namespace

TEST(Params, AChoiceIsReadByNameDefaultsToTheMemberAndRefusesOtherNames) {
    EXPECT_EQ(readParams<ChoiceParams>(Config::fromString("{}")).law, Law::kPd);
    for (const auto& [name, law] :
         {std::pair{"zmp", Law::kZmp}, std::pair{"pd", Law::kPd}, std::pair{"hold", Law::kHold}}) {
        EXPECT_EQ(readParams<ChoiceParams>(Config::fromString(std::string("law: ") + name)).law,
                  law)
            << name;
    }
    for (const char* bad : {"law: ZMP", "law: 1", "law: ''"}) {
        try {
            readParams<ChoiceParams>(Config::fromString(bad));
            ADD_FAILURE() << bad << " was accepted";
        } catch (const ConfigError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("law"), std::string::npos) << what;
            EXPECT_NE(what.find("zmp, pd, hold"), std::string::npos) << what;
        }
    }
    const auto t = paramTable<ChoiceParams>();
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].type, "choice");
    EXPECT_EQ(t[0].default_value, "pd");
    EXPECT_EQ(t[0].doc, "which law (zmp, pd, hold)");
}
