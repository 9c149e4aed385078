#pragma once
// Decoding (and encoding) of any LCM message described by a Schema into a flat list of named
// values: arrays are flattened as name[i] / name[i][j], nested structs as outer.inner.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "stride/lcmschema/schema.hpp"

namespace stride::lcmschema {

// Thrown for bytes that are not a valid message of the type (truncated, bad hash, negative
// array size, ...); the message says what and at which byte offset.
class DecodeError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};
class EncodeError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Integers (int8..int64, byte, boolean as 0/1) are int64_t; float and double are double.
using Value = std::variant<int64_t, double, std::string>;

struct Field {
    std::string name;  // "gyro_rad_s[2]", "swing_pos_m[4][1]", "pose.position[0]"
    Kind kind = Kind::Double;
    Value value;
};

struct Decoded {
    const StructType* type = nullptr;
    std::vector<Field> fields;
    std::size_t bytes_used = 0;  // including the 8-byte fingerprint
};

// Fingerprint at the start of an encoded message (big-endian); throws if len < 8.
uint64_t readFingerprint(const void* data, std::size_t len);

// Decodes a message whose type is found by its fingerprint; throws DecodeError (also for an
// unknown fingerprint).
Decoded decode(const Schema& schema, const void* data, std::size_t len);
// Decodes as the given type; the fingerprint must match.
Decoded decodeAs(const Schema& schema, const StructType& type, const void* data, std::size_t len);

// Encodes fields given in decode order (names are checked) as a message of `type`; variable array
// lengths are taken from the size members' values in `fields`.
std::vector<uint8_t> encode(const Schema& schema, const StructType& type,
                            const std::vector<Field>& fields);

// Text of a value: integers in decimal, floating point as the shortest text that reads back
// to the same value (float fields at float precision), strings as they are.
std::string formatValue(const Field& f);
// `s` as a JSON string literal: quoted, with double quote and backslash escaped and control
// characters as six-character unicode escapes (the tools' --json outputs).
std::string jsonString(const std::string& s);
// Value as a double (strings: NaN); for plotting and statistics.
double toDouble(const Value& v);

}  // namespace stride::lcmschema
