#pragma once
// The LCM type language (the subset lcm-gen 1.3.1 accepts) parsed at run time, with each type's
// fingerprint computed exactly as lcm-gen computes it, so tools can name and decode any stride
// message without being rebuilt when a type changes.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace stride::lcmschema {

// Thrown for a .lcm file that does not parse or a type that cannot be resolved; the message names
// the file, the line and what was expected.
class SchemaError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

enum class Kind { Int8, Int16, Int32, Int64, Float, Double, String, Boolean, Byte, Struct };

// LCM spelling of a primitive kind ("int8_t", "double", ...); "struct" for Kind::Struct.
const char* kindName(Kind k);
// Kind of a primitive LCM type name, or nullopt for a (struct) type name.
std::optional<Kind> primitiveKind(const std::string& lcm_type_name);
inline bool isInteger(Kind k) {
    return k == Kind::Int8 || k == Kind::Int16 || k == Kind::Int32 || k == Kind::Int64 ||
           k == Kind::Byte || k == Kind::Boolean;
}

struct Dimension {
    bool variable = false;   // true: size is the value of the earlier integer member `size`
    std::string size;        // as written: a decimal literal or a member name (hashed as text)
    int64_t fixed_size = 0;  // the literal when !variable
};

struct Member {
    std::string name;
    std::string type_name;  // "double", or the fully qualified struct name "stride.foo_t"
    Kind kind = Kind::Double;
    std::vector<Dimension> dims;
    int line = 0;
};

struct Constant {
    std::string type_name;
    std::string name;
    std::string value;  // literal as written
};

struct StructType {
    std::string package;  // "" when the file has no package statement
    std::string name;     // short name, "imu_t"
    std::vector<Member> members;
    std::vector<Constant> constants;
    std::string file;
    int line = 0;
    int64_t base_hash = 0;     // lcm-gen's per-struct hash (no member types folded in)
    uint64_t fingerprint = 0;  // recursive hash that starts every encoded message
    std::string fullName() const { return package.empty() ? name : package + "." + name; }
};

class Checker;

class Schema {
  public:
    // Parses every *.lcm file of `dir` (sorted by name) and resolves the types.
    static Schema loadDirectory(const std::filesystem::path& dir);
    // Loads the default schema directory (see defaultSchemaDirectory()); `override_dir` wins when
    // not empty.
    static Schema loadDefault(const std::string& override_dir = "");

    // Adds the types of one .lcm source; `origin` names it in errors. Call resolve() afterwards.
    void addSource(const std::string& text, const std::string& origin);
    void addFile(const std::filesystem::path& file);
    // Resolves member struct types and computes fingerprints. Throws SchemaError.
    void resolve();

    const std::vector<StructType>& types() const { return types_; }
    // By fully qualified name ("stride.imu_t"); a short name is accepted when it is unique.
    const StructType* find(const std::string& name) const;
    const StructType* findByFingerprint(uint64_t fingerprint) const;
    // The structural check of every type (stride/lcmschema/check.hpp), compiled by resolve().
    const Checker& checker() const;

  private:
    uint64_t computeHash(const StructType& t, std::vector<const StructType*>& parents) const;
    std::vector<StructType> types_;
    std::map<std::string, std::size_t> by_name_;
    std::map<uint64_t, std::size_t> by_fingerprint_;
    std::shared_ptr<const Checker> checker_;
};

// lcm-gen's hash of one struct's members (names, primitive type names, dimensions), before the
// member structs' hashes are added.
int64_t structBaseHash(const StructType& t);

// Schema directory: `override_dir` if not empty, else env STRIDE_LCM_SCHEMA_DIR if set, else the
// project's lcmtypes/ source directory (compile-time default).
std::filesystem::path defaultSchemaDirectory(const std::string& override_dir = "");

}  // namespace stride::lcmschema
