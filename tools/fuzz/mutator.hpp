#pragma once
// Structure-aware mutations of encoded LCM messages, for stride-fuzz: the schema's walk
// (stride/lcmschema/check.hpp) finds every length field, array size, number and string, and a
// mutation rewrites one of them (or flips bits, cuts, appends, replaces the body), keeping the
// fingerprint and stamping the message with the time the caller gives. No LCM here.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "stride/lcmschema/check.hpp"

namespace stride::fuzz {

enum class Mutation {
    StringLength,  // a string length: 0, negative, huge, one off, past the end
    ArraySize,     // a variable array size: negative, huge, one off, zero
    Number,        // a float/double: NaN, +-Inf, huge (1e300, DBL_MAX, 1e10)
    BitFlip,       // 1-3 bit flips anywhere after the time stamp
    Truncate,      // cut at a random length
    Append,        // 1-64 junk bytes appended
    RandomBody,    // everything after the fingerprint random
    kCount
};
const char* mutationName(Mutation m);

class Mutator {
  public:
    Mutator(const lcmschema::Checker& checker, uint64_t seed) : checker_(checker), rng_(seed) {}

    // A mutated copy of `base` (a valid message with fingerprint `fp` whose first member is the
    // int64 utime), stamped with utime_us. `applied` tells which mutation it was: a requested
    // one that does not apply (no string in the type) falls back to BitFlip.
    std::vector<uint8_t> mutate(uint64_t fp, const std::vector<uint8_t>& base, int64_t utime_us,
                                Mutation kind, Mutation& applied);

  private:
    const lcmschema::Checker& checker_;
    std::mt19937_64 rng_;
};

// Writes utime_us big-endian at byte 8 (the first member of every stride type).
void stamp(std::vector<uint8_t>& msg, int64_t utime_us);

}  // namespace stride::fuzz
