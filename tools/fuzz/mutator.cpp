#include "mutator.hpp"

#include <cstring>
#include <limits>

namespace stride::fuzz {

namespace {

void putBE(std::vector<uint8_t>& b, std::size_t at, uint64_t v, std::size_t bytes) {
    for (std::size_t i = 0; i < bytes; ++i)
        b[at + i] = static_cast<uint8_t>(v >> (8 * (bytes - 1 - i)));
}
uint64_t getBE(const std::vector<uint8_t>& b, std::size_t at, std::size_t bytes) {
    uint64_t v = 0;
    for (std::size_t i = 0; i < bytes; ++i) v = (v << 8) | b[at + i];
    return v;
}

}  // namespace

const char* mutationName(Mutation m) {
    switch (m) {
        case Mutation::StringLength:
            return "string_length";
        case Mutation::ArraySize:
            return "array_size";
        case Mutation::Number:
            return "number";
        case Mutation::BitFlip:
            return "bit_flip";
        case Mutation::Truncate:
            return "truncate";
        case Mutation::Append:
            return "append";
        case Mutation::RandomBody:
            return "random_body";
        case Mutation::kCount:
            break;
    }
    return "?";
}

void stamp(std::vector<uint8_t>& msg, int64_t utime_us) {
    if (msg.size() >= 16) putBE(msg, 8, static_cast<uint64_t>(utime_us), 8);
}

std::vector<uint8_t> Mutator::mutate(uint64_t fp, const std::vector<uint8_t>& base,
                                     int64_t utime_us, Mutation kind, Mutation& applied) {
    std::vector<uint8_t> m = base;
    stamp(m, utime_us);
    std::vector<lcmschema::Slot> slots;
    checker_.walk(fp, m.data(), m.size(), [&](const lcmschema::Slot& s) { slots.push_back(s); });
    auto pick = [&](auto pred) -> const lcmschema::Slot* {
        std::vector<const lcmschema::Slot*> c;
        for (const auto& s : slots)
            if (pred(s)) c.push_back(&s);
        return c.empty() ? nullptr : c[rng_() % c.size()];
    };
    applied = kind;
    switch (kind) {
        case Mutation::StringLength: {
            const auto* s = pick([](const lcmschema::Slot& x) {
                return x.role == lcmschema::SlotRole::StringLength;
            });
            if (s == nullptr) break;
            const auto len = static_cast<int32_t>(getBE(m, s->offset, 4));
            const int32_t left = static_cast<int32_t>(m.size() - s->offset - 4);
            const int32_t choices[] = {0,
                                       -1,
                                       std::numeric_limits<int32_t>::min(),
                                       std::numeric_limits<int32_t>::max(),
                                       left + 1,
                                       len - 1,
                                       len + 1,
                                       static_cast<int32_t>(rng_())};
            putBE(m, s->offset, static_cast<uint32_t>(choices[rng_() % 8]), 4);
            return m;
        }
        case Mutation::ArraySize: {
            const auto* s = pick(
                [](const lcmschema::Slot& x) { return x.role == lcmschema::SlotRole::ArraySize; });
            if (s == nullptr) break;
            const auto n = static_cast<int64_t>(getBE(m, s->offset, s->size));
            const int64_t choices[] = {-1, 0, n + 1, n - 1, 0x7fff, 0x7fffffff, n * 2 + 3};
            putBE(m, s->offset, static_cast<uint64_t>(choices[rng_() % 7]), s->size);
            return m;
        }
        case Mutation::Number: {
            const auto* s = pick([](const lcmschema::Slot& x) {
                return x.role == lcmschema::SlotRole::Value &&
                       (x.kind == lcmschema::Kind::Double || x.kind == lcmschema::Kind::Float);
            });
            if (s == nullptr) break;
            const double choices[] = {std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(),
                                      1e300,
                                      -std::numeric_limits<double>::max(),
                                      1e10,
                                      -std::numeric_limits<double>::signaling_NaN()};
            const double x = choices[rng_() % 7];
            if (s->kind == lcmschema::Kind::Double) {
                uint64_t u;
                std::memcpy(&u, &x, 8);
                putBE(m, s->offset, u, 8);
            } else {
                const auto f = static_cast<float>(x);
                uint32_t u;
                std::memcpy(&u, &f, 4);
                putBE(m, s->offset, u, 4);
            }
            return m;
        }
        case Mutation::Truncate:
            m.resize(rng_() % m.size());
            return m;
        case Mutation::Append:
            for (int n = 1 + static_cast<int>(rng_() % 64); n > 0; --n)
                m.push_back(static_cast<uint8_t>(rng_()));
            return m;
        case Mutation::RandomBody:
            m.resize(8 + rng_() % 600);
            for (std::size_t i = 8; i < m.size(); ++i) m[i] = static_cast<uint8_t>(rng_());
            return m;
        case Mutation::BitFlip:
        case Mutation::kCount:
            break;
    }
    applied = Mutation::BitFlip;
    // After the fingerprint and the time stamp: the stamp stays the current time.
    if (m.size() > 16) {
        for (int n = 1 + static_cast<int>(rng_() % 3); n > 0; --n)
            m[16 + rng_() % (m.size() - 16)] ^= static_cast<uint8_t>(1u << (rng_() % 8));
    }
    return m;
}

}  // namespace stride::fuzz
