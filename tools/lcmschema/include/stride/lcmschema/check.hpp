#pragma once
// Structural check of encoded LCM messages, table-driven from the schema: one checker for every
// type, compiled once from the parsed .lcm files. It runs before any decoder (the generated C++
// decoders of LCM 1.3 trust string and array lengths) and never reads past the datagram.
//
// A message passes when: the 8-byte fingerprint is the type's; every string length is >= 1, fits
// in the bytes that remain and ends on the NUL lcm-gen writes; every variable array size is >= 0
// and its elements fit in the bytes that remain (nested arrays and struct members included); and
// the message ends exactly at the end of the datagram (junk appended is refused). Then every
// float and double must be finite, and no larger in magnitude than kMaxMagnitude.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "stride/lcmschema/schema.hpp"

namespace stride::lcmschema {

// Largest magnitude a float or double field may carry. No quantity in the stride types comes
// near it (metres, radians, newtons, seconds, microseconds of jitter); 1e300 or FLT_MAX is a
// corrupted or forged value, refused before it reaches any filter.
inline constexpr double kMaxMagnitude = 1e9;

// Outcome, in the order the checks are made: structure first (a structurally broken message is
// "malformed" whatever its numbers), then the numbers.
enum class Verdict { Ok, Malformed, NotFinite, Huge };
// Bytes of one encoded primitive; strings: 5, the smallest (a length of 1 and the NUL); structs 0.
std::size_t wireSize(Kind k);

// The reject counter suffix of a verdict: "", "malformed", "nan", "huge".
const char* verdictReason(Verdict v);

struct CheckResult {
    Verdict verdict = Verdict::Ok;
    std::size_t offset = 0;    // byte where the first problem was found
    const char* problem = "";  // static text: "string length < 1", "trailing bytes", ...
    std::string member;        // member path of the problem ("name[3]"), empty if none
    bool ok() const { return verdict == Verdict::Ok; }
    // "malformed: string length < 1 at byte 41 (name[3])"
    std::string describe() const;
};

// One encoded primitive the check walked over; the fuzzer mutates messages through these.
enum class SlotRole { Fingerprint, Value, StringLength, StringBody, ArraySize };
struct Slot {
    std::size_t offset = 0;  // first byte
    std::size_t size = 0;    // bytes
    Kind kind = Kind::Int8;
    SlotRole role = SlotRole::Value;
};

class Checker {
  public:
    // Compiles every type of a resolved schema. Throws SchemaError for a type the check cannot
    // represent (more than kMaxMembers members).
    explicit Checker(const Schema& schema);
    static constexpr std::size_t kMaxMembers = 256;

    // Checks `data` as a message of the type with this fingerprint (the caller's expected type).
    CheckResult check(uint64_t fingerprint, const void* data, std::size_t len) const;
    // As check(), and reports every primitive walked over to `on_slot` (stops at the first
    // structural problem).
    CheckResult walk(uint64_t fingerprint, const void* data, std::size_t len,
                     const std::function<void(const Slot&)>& on_slot) const;
    bool knows(uint64_t fingerprint) const;

    struct Dim {
        bool variable = false;
        int64_t fixed = 0;
        std::size_t size_member = 0;  // index of the integer member holding the size
    };
    struct Row {
        std::string name;
        Kind kind = Kind::Int8;
        std::size_t wire_size = 0;  // bytes of one primitive element (strings: 5, the minimum)
        int sub = -1;               // struct member: index of its table
        std::vector<Dim> dims;
        bool scalar_int = false;  // an integer member another member may use as array size
        bool is_size = false;     // ... and one that does
    };
    struct Table {
        uint64_t fingerprint = 0;
        std::string name;
        std::vector<Row> rows;
    };

  private:
    CheckResult run(uint64_t fingerprint, const void* data, std::size_t len,
                    const std::function<void(const Slot&)>* on_slot) const;
    std::vector<Table> tables_;  // same order as Schema::types()
};

}  // namespace stride::lcmschema
