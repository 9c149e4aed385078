#pragma once
// One declaration per parameter.
//
// A params struct holds its defaults as member initializers and lists every field once, with its
// range, unit and a line of doc, in a member template:
//
//   struct LipmParams {
//       double com_height_m = 0.45;
//       bool enabled = true;
//       template <class V>
//       void describe(V& v) {
//           v.param("com_height_m", com_height_m, {0.1, 2.0}, "m", "CoM height of the LIPM");
//           v.flag("enabled", enabled, "use the model");
//       }
//   };
//
// readParams() reads a struct from a config section with those ranges (the fallback is the
// member's own default, so the YAML, the resolved dump and the docs cannot disagree), and
// paramTable() lists name / default / range / unit / doc for documentation and tests. Nested
// structs: v.section("name", sub) (sub has its own describe()). Fixed-size vectors:
// v.vector("name", vec, {lo, hi}, "unit", "doc") keeps the default's length; v.list(...) (same
// arguments) takes any length. Enumerations by name:
// v.choice("name", e, {{"a", E::kA}, {"b", E::kB}}, "doc") (any other name is refused).

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "stride/common/config.hpp"

namespace stride::common {

struct ParamRange {
    double lo;
    double hi;
};

// The names of an enumeration's values, in the order a doc lists them.
template <class E>
using ParamChoices = std::initializer_list<std::pair<const char*, E>>;

// One row of paramTable(): a parameter as declared.
struct ParamInfo {
    std::string name;  // dotted path inside the struct ("halt.leg_extension")
    std::string type;  // "double", "int", "bool", "string", "vector", "list", "choice"
    std::string default_value;
    double lo = 0.0;
    double hi = 0.0;  // lo == hi == 0 for types without a range
    std::string unit;
    std::string doc;
};

namespace detail {

// The name of `v` among `choices` ("" if it has none).
template <class E>
std::string choiceName(E v, ParamChoices<E> choices) {
    for (const auto& [name, value] : choices)
        if (value == v) return name;
    return "";
}

// "a, b, c".
template <class E>
std::string choiceList(ParamChoices<E> choices) {
    std::string s;
    for (const auto& c : choices) s += (s.empty() ? "" : ", ") + std::string(c.first);
    return s;
}

// Reads every described field from a Config section, range-checked.
class ParamReader {
  public:
    explicit ParamReader(const Config& c) : c_(c) {}
    void param(const char* key, double& v, ParamRange r, const char* /*unit*/, const char*) {
        v = c_.getInRange(key, v, r.lo, r.hi);
    }
    void param(const char* key, int& v, ParamRange r, const char* /*unit*/, const char*) {
        const double d = c_.getInRange(key, static_cast<double>(v), r.lo, r.hi);
        if (d != static_cast<double>(static_cast<int>(d))) c_.fail(key, "must be an integer");
        v = static_cast<int>(d);
    }
    void flag(const char* key, bool& v, const char*) { v = c_.get<bool>(key, v); }
    void text(const char* key, std::string& v, const char*) { v = c_.get<std::string>(key, v); }
    void vector(const char* key, std::vector<double>& v, ParamRange r, const char*, const char*) {
        v = c_.getVector(key, v.size(), v);
        checkRange(key, v, r);
    }
    void list(const char* key, std::vector<double>& v, ParamRange r, const char*, const char*) {
        v = c_.get<std::vector<double>>(key, v);
        checkRange(key, v, r);
    }
    template <class E>
    void choice(const char* key, E& v, ParamChoices<E> choices, const char*) {
        const auto name = c_.get<std::string>(key, choiceName(v, choices));
        for (const auto& [n, value] : choices) {
            if (name == n) {
                v = value;
                return;
            }
        }
        c_.fail(key, "unknown value '" + name + "' (" + choiceList(choices) + ")");
    }
    template <class Sub>
    void section(const char* key, Sub& s) {
        ParamReader sub(c_.optionalSection(key));
        s.describe(sub);
    }

  private:
    void checkRange(const char* key, const std::vector<double>& v, ParamRange r) const {
        for (double x : v) {
            if (x < r.lo || x > r.hi)
                c_.fail(key, "value " + std::to_string(x) + " out of range [" +
                                 std::to_string(r.lo) + ", " + std::to_string(r.hi) + "]");
        }
    }
    Config c_;
};

// Lists every described field.
class ParamLister {
  public:
    explicit ParamLister(std::vector<ParamInfo>& out, std::string prefix = "")
        : out_(out), prefix_(std::move(prefix)) {}
    void param(const char* key, double& v, ParamRange r, const char* unit, const char* doc) {
        out_.push_back({prefix_ + key, "double", num(v), r.lo, r.hi, unit, doc});
    }
    void param(const char* key, int& v, ParamRange r, const char* unit, const char* doc) {
        out_.push_back({prefix_ + key, "int", std::to_string(v), r.lo, r.hi, unit, doc});
    }
    void flag(const char* key, bool& v, const char* doc) {
        out_.push_back({prefix_ + key, "bool", v ? "true" : "false", 0.0, 0.0, "", doc});
    }
    void text(const char* key, std::string& v, const char* doc) {
        out_.push_back({prefix_ + key, "string", v, 0.0, 0.0, "", doc});
    }
    void vector(const char* key, std::vector<double>& v, ParamRange r, const char* unit,
                const char* doc) {
        std::string s = "[";
        for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
        out_.push_back({prefix_ + key, "vector", s + "]", r.lo, r.hi, unit, doc});
    }
    void list(const char* key, std::vector<double>& v, ParamRange r, const char* unit,
              const char* doc) {
        vector(key, v, r, unit, doc);
        out_.back().type = "list";
    }
    template <class E>
    void choice(const char* key, E& v, ParamChoices<E> choices, const char* doc) {
        out_.push_back({prefix_ + key, "choice", choiceName(v, choices), 0.0, 0.0, "",
                        std::string(doc) + " (" + choiceList(choices) + ")"});
    }
    template <class Sub>
    void section(const char* key, Sub& s) {
        ParamLister sub(out_, prefix_ + key + ".");
        s.describe(sub);
    }

  private:
    static std::string num(double v);
    std::vector<ParamInfo>& out_;
    std::string prefix_;
};

}  // namespace detail

// Reads `p` from section `c`: each described key is optional, its fallback the member's current
// value (the default, for a default-constructed struct), range-checked; the keys read are marked
// used, so Config::finish() still catches a misspelt one.
template <class P>
P readParams(const Config& c, P p = P{}) {
    detail::ParamReader r(c);
    p.describe(r);
    return p;
}

// Every parameter of a default-constructed P, as declared.
template <class P>
std::vector<ParamInfo> paramTable() {
    P p{};
    std::vector<ParamInfo> out;
    detail::ParamLister l(out);
    p.describe(l);
    return out;
}

}  // namespace stride::common
