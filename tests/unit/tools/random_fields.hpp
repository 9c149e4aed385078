#pragma once
// Random field values for any schema type, in decode order, for encode/decode round trips.

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "stride/lcmschema/codec.hpp"

namespace stride::lcmschema::test {

class RandomFields {
  public:
    explicit RandomFields(const Schema& s, uint32_t seed) : schema_(s), rng_(seed) {}

    std::vector<Field> make(const StructType& t) {
        std::vector<Field> out;
        fill(t, "", out, 0);
        return out;
    }

  private:
    void fill(const StructType& t, const std::string& prefix, std::vector<Field>& out, int depth) {
        std::set<std::string> size_members;
        for (const Member& m : t.members)
            for (const Dimension& d : m.dims)
                if (d.variable) size_members.insert(d.size);
        std::map<std::string, int64_t> ints;
        for (const Member& m : t.members) {
            std::vector<int64_t> sizes;
            for (const Dimension& d : m.dims)
                sizes.push_back(d.variable ? ints[d.size] : d.fixed_size);
            auto element = [&](const std::string& name) {
                if (m.kind == Kind::Struct) {
                    fill(*schema_.find(m.type_name), name + ".", out, depth + 1);
                    return;
                }
                Field f{name, m.kind, value(m.kind, size_members.count(m.name) > 0, depth)};
                out.push_back(f);
            };
            if (sizes.empty()) {
                element(prefix + m.name);
                if (isInteger(m.kind)) ints[m.name] = std::get<int64_t>(out.back().value);
                continue;
            }
            std::vector<int64_t> idx(sizes.size(), 0);
            bool empty = false;
            for (int64_t s : sizes) empty = empty || s == 0;
            while (!empty) {
                std::string suffix;
                for (int64_t i : idx) suffix += "[" + std::to_string(i) + "]";
                element(prefix + m.name + suffix);
                std::size_t d = sizes.size();
                bool done = true;
                while (d > 0) {
                    --d;
                    if (++idx[d] < sizes[d]) {
                        done = false;
                        break;
                    }
                    idx[d] = 0;
                }
                if (done) break;
            }
        }
    }

    Value value(Kind k, bool is_size, int depth) {
        std::uniform_int_distribution<int> small(0, depth > 1 ? 0 : 3);
        if (is_size) return static_cast<int64_t>(small(rng_));
        auto bits = [&](int n) {
            const auto v = static_cast<int64_t>(rng_());
            const int shift = 64 - n;
            return (v << shift) >> shift;  // sign-extended n-bit value
        };
        switch (k) {
            case Kind::Int8:
                return bits(8);
            case Kind::Int16:
                return bits(16);
            case Kind::Int32:
                return bits(32);
            case Kind::Int64:
                return static_cast<int64_t>(rng_());
            case Kind::Byte:
                return static_cast<int64_t>(rng_() & 0xff);
            case Kind::Boolean:
                return static_cast<int64_t>(rng_() & 1);
            case Kind::Float:
                return static_cast<double>(static_cast<float>(real()));
            case Kind::Double:
                return real();
            case Kind::String: {
                std::string s;
                const int n = static_cast<int>(rng_() % 12);
                for (int i = 0; i < n; ++i) s += static_cast<char>(' ' + rng_() % 95);
                return s;
            }
            case Kind::Struct:
                break;
        }
        return int64_t{0};
    }
    double real() {
        const uint32_t r = rng_() % 100;
        if (r == 0) return std::numeric_limits<double>::infinity();
        if (r == 1) return -0.0;
        std::normal_distribution<double> n(0.0, 1.0);
        return n(rng_) * std::pow(10.0, static_cast<int>(rng_() % 13) - 6);
    }

    const Schema& schema_;
    std::mt19937_64 rng_;
};

}  // namespace stride::lcmschema::test
