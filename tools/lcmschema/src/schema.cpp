#include "stride/lcmschema/schema.hpp"

#include "stride/lcmschema/check.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#ifndef STRIDE_LCMSCHEMA_DEFAULT_DIR
#define STRIDE_LCMSCHEMA_DEFAULT_DIR ""
#endif

namespace stride::lcmschema {

const char* kindName(Kind k) {
    switch (k) {
        case Kind::Int8:
            return "int8_t";
        case Kind::Int16:
            return "int16_t";
        case Kind::Int32:
            return "int32_t";
        case Kind::Int64:
            return "int64_t";
        case Kind::Float:
            return "float";
        case Kind::Double:
            return "double";
        case Kind::String:
            return "string";
        case Kind::Boolean:
            return "boolean";
        case Kind::Byte:
            return "byte";
        case Kind::Struct:
            return "struct";
    }
    return "?";
}

std::optional<Kind> primitiveKind(const std::string& n) {
    static const std::map<std::string, Kind> kinds = {
        {"int8_t", Kind::Int8},   {"int16_t", Kind::Int16},   {"int32_t", Kind::Int32},
        {"int64_t", Kind::Int64}, {"float", Kind::Float},     {"double", Kind::Double},
        {"string", Kind::String}, {"boolean", Kind::Boolean}, {"byte", Kind::Byte}};
    auto it = kinds.find(n);
    if (it == kinds.end()) return std::nullopt;
    return it->second;
}

namespace {

struct Token {
    std::string text;
    int line = 0;
};

bool isIdentStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool isIdentChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}

// Splits LCM source into identifiers, numbers and single-character punctuation; drops comments.
std::vector<Token> tokenize(const std::string& s, const std::string& origin) {
    std::vector<Token> out;
    int line = 1;
    std::size_t i = 0;
    while (i < s.size()) {
        const char c = s[i];
        if (c == '\n') {
            ++line;
            ++i;
        } else if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
        } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
            while (i < s.size() && s[i] != '\n') ++i;
        } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
            const int start_line = line;
            i += 2;
            while (i + 1 < s.size() && !(s[i] == '*' && s[i + 1] == '/')) {
                if (s[i] == '\n') ++line;
                ++i;
            }
            if (i + 1 >= s.size()) {
                throw SchemaError(origin + ":" + std::to_string(start_line) +
                                  ": unterminated /* comment");
            }
            i += 2;
        } else if (isIdentStart(c)) {
            std::size_t j = i;
            while (j < s.size() && isIdentChar(s[j])) ++j;
            out.push_back({s.substr(i, j - i), line});
            i = j;
        } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' ||
                   (c == '.' && i + 1 < s.size() &&
                    std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
            // Numeric literal: sign, digits, hex, fraction, exponent.
            std::size_t j = i + 1;
            while (j < s.size() &&
                   (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '.' ||
                    ((s[j] == '-' || s[j] == '+') && (s[j - 1] == 'e' || s[j - 1] == 'E'))))
                ++j;
            out.push_back({s.substr(i, j - i), line});
            i = j;
        } else if (std::strchr("{}[];,=", c) != nullptr) {
            out.push_back({std::string(1, c), line});
            ++i;
        } else {
            throw SchemaError(origin + ":" + std::to_string(line) + ": unexpected character '" +
                              std::string(1, c) + "'");
        }
    }
    return out;
}

bool isIdentifier(const std::string& t) {
    if (t.empty() || !isIdentStart(t[0])) return false;
    return std::all_of(t.begin(), t.end(), isIdentChar);
}
bool isPlainIdentifier(const std::string& t) {
    return isIdentifier(t) && t.find('.') == std::string::npos;
}

class Parser {
  public:
    Parser(std::vector<Token> toks, std::string origin)
        : toks_(std::move(toks)), origin_(std::move(origin)) {}

    std::vector<StructType> parse() {
        std::vector<StructType> out;
        std::string package;
        while (!atEnd()) {
            const Token& t = next();
            if (t.text == "package") {
                if (!out.empty()) fail(t, "'package' must come before the first struct");
                const Token& name = next();
                if (!isIdentifier(name.text)) fail(name, "expected a package name");
                package = name.text;
                expect(";");
            } else if (t.text == "struct") {
                out.push_back(parseStruct(package, t.line));
            } else if (t.text == "enum") {
                fail(t, "'enum' is not supported (deprecated in LCM); use const members");
            } else {
                fail(t, "expected 'package' or 'struct', found '" + t.text + "'");
            }
        }
        return out;
    }

  private:
    StructType parseStruct(const std::string& package, int line) {
        StructType st;
        st.package = package;
        st.file = origin_;
        st.line = line;
        const Token& name = next();
        if (!isPlainIdentifier(name.text)) fail(name, "expected a struct name");
        st.name = name.text;
        expect("{");
        while (true) {
            if (atEnd()) fail(toks_.back(), "missing '}' at the end of struct " + st.name);
            if (peek().text == "}") {
                next();
                break;
            }
            if (peek().text == "const") {
                next();
                parseConst(st);
            } else {
                parseMembers(st, package);
            }
        }
        return st;
    }

    void parseConst(StructType& st) {
        const Token& type = next();
        const auto kind = primitiveKind(type.text);
        if (!kind || *kind == Kind::String || *kind == Kind::Boolean || *kind == Kind::Byte)
            fail(type,
                 "const type must be an integer or floating point type, not '" + type.text + "'");
        while (true) {
            const Token& name = next();
            if (!isPlainIdentifier(name.text)) fail(name, "expected a constant name");
            expect("=");
            const Token& value = next();
            if (value.text.empty() || isIdentStart(value.text[0]))
                fail(value, "expected a numeric value for constant " + name.text);
            st.constants.push_back({type.text, name.text, value.text});
            const Token& sep = next();
            if (sep.text == ";") return;
            if (sep.text != ",")
                fail(sep,
                     "expected ';' after constant '" + name.text + "', found '" + sep.text + "'");
        }
    }

    void parseMembers(StructType& st, const std::string& package) {
        const Token& type = next();
        if (!isIdentifier(type.text))
            fail(type, "expected a member type, found '" + type.text + "'");
        Member proto;
        proto.type_name = type.text;
        if (auto k = primitiveKind(type.text)) {
            proto.kind = *k;
        } else {
            proto.kind = Kind::Struct;
            if (type.text.find('.') == std::string::npos && !package.empty())
                proto.type_name = package + "." + type.text;
        }
        while (true) {
            Member m = proto;
            const Token& name = next();
            if (!isPlainIdentifier(name.text))
                fail(name, "expected a member name after '" + type.text + "'");
            m.name = name.text;
            m.line = name.line;
            for (const Member& other : st.members)
                if (other.name == m.name) fail(name, "duplicate member '" + m.name + "'");
            while (peek().text == "[") {
                next();
                const Token& size = next();
                Dimension d;
                d.size = size.text;
                if (!size.text.empty() && std::isdigit(static_cast<unsigned char>(size.text[0]))) {
                    char* end = nullptr;
                    d.fixed_size = std::strtoll(size.text.c_str(), &end, 10);
                    if (*end != '\0' || d.fixed_size <= 0)
                        fail(size,
                             "array size must be a positive decimal integer or a member name");
                } else if (isPlainIdentifier(size.text)) {
                    d.variable = true;
                    auto it = std::find_if(st.members.begin(), st.members.end(),
                                           [&](const Member& o) { return o.name == size.text; });
                    if (it == st.members.end())
                        fail(size, "array size '" + size.text +
                                       "' is not an integer member declared before '" + m.name +
                                       "' (const-sized arrays need LCM >= 1.4)");
                    if (!it->dims.empty() || !isInteger(it->kind) || it->kind == Kind::Boolean)
                        fail(size,
                             "array size '" + size.text + "' must be a scalar integer member");
                } else {
                    fail(size, "expected an array size");
                }
                expect("]");
                m.dims.push_back(d);
            }
            st.members.push_back(m);
            const Token& sep = next();
            if (sep.text == ";") return;
            if (sep.text != ",")
                fail(sep, "expected ';' after member '" + m.name + "', found '" + sep.text + "'");
        }
    }

    bool atEnd() const { return pos_ >= toks_.size(); }
    const Token& peek() const {
        static const Token eof{"<end of file>", 0};
        return atEnd() ? eof : toks_[pos_];
    }
    const Token& next() {
        if (atEnd()) {
            const int line = toks_.empty() ? 1 : toks_.back().line;
            throw SchemaError(origin_ + ":" + std::to_string(line) + ": unexpected end of file");
        }
        return toks_[pos_++];
    }
    void expect(const std::string& s) {
        const Token& t = next();
        if (t.text != s) fail(t, "expected '" + s + "', found '" + t.text + "'");
    }
    [[noreturn]] void fail(const Token& t, const std::string& why) const {
        throw SchemaError(origin_ + ":" + std::to_string(t.line) + ": " + why);
    }

    std::vector<Token> toks_;
    std::string origin_;
    std::size_t pos_ = 0;
};

// lcm-gen's hash step (lcmgen.c hash_update): signed 64-bit, arithmetic right shift, the byte
// added as a signed char.
int64_t hashUpdate(int64_t v, char c) {
    const uint64_t u = static_cast<uint64_t>(v);
    const uint64_t mixed = (u << 8) ^ static_cast<uint64_t>(v >> 55);
    return static_cast<int64_t>(mixed + static_cast<uint64_t>(static_cast<int64_t>(c)));
}
int64_t hashString(int64_t v, const std::string& s) {
    v = hashUpdate(v, static_cast<char>(s.size()));
    for (char c : s) v = hashUpdate(v, c);
    return v;
}

}  // namespace

int64_t structBaseHash(const StructType& t) {
    // The struct's own name is deliberately not hashed (lcm-gen: renames stay compatible).
    int64_t v = 0x12345678;
    for (const Member& m : t.members) {
        v = hashString(v, m.name);
        if (m.kind != Kind::Struct) v = hashString(v, m.type_name);
        v = hashUpdate(v, static_cast<char>(m.dims.size()));
        for (const Dimension& d : m.dims) {
            v = hashUpdate(v, d.variable ? 1 : 0);  // LCM_CONST = 0, LCM_VAR = 1
            v = hashString(v, d.size);
        }
    }
    return v;
}

void Schema::addSource(const std::string& text, const std::string& origin) {
    Parser p(tokenize(text, origin), origin);
    for (StructType& st : p.parse()) {
        const std::string full = st.fullName();
        auto it = by_name_.find(full);
        if (it != by_name_.end()) {
            const StructType& prev = types_[it->second];
            throw SchemaError(origin + ":" + std::to_string(st.line) + ": type " + full +
                              " is already defined in " + prev.file + ":" +
                              std::to_string(prev.line));
        }
        by_name_[full] = types_.size();
        types_.push_back(std::move(st));
    }
}

void Schema::addFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw SchemaError(file.string() + ": cannot open LCM type file");
    std::stringstream ss;
    ss << in.rdbuf();
    addSource(ss.str(), file.string());
}

uint64_t Schema::computeHash(const StructType& t, std::vector<const StructType*>& parents) const {
    // As the generated C++ _computeHash(): a type already on the path contributes 0 (recursion).
    if (std::find(parents.begin(), parents.end(), &t) != parents.end()) return 0;
    parents.push_back(&t);
    uint64_t h = static_cast<uint64_t>(t.base_hash);
    for (const Member& m : t.members) {
        if (m.kind != Kind::Struct) continue;
        h += computeHash(types_[by_name_.at(m.type_name)], parents);
    }
    parents.pop_back();
    return (h << 1) + ((h >> 63) & 1);
}

void Schema::resolve() {
    for (const StructType& t : types_) {
        for (const Member& m : t.members) {
            if (m.kind == Kind::Struct && by_name_.find(m.type_name) == by_name_.end()) {
                throw SchemaError(t.file + ":" + std::to_string(m.line) + ": member '" + m.name +
                                  "' of " + t.fullName() + " has unknown type '" + m.type_name +
                                  "'");
            }
        }
    }
    for (StructType& t : types_) t.base_hash = structBaseHash(t);
    by_fingerprint_.clear();
    for (std::size_t i = 0; i < types_.size(); ++i) {
        std::vector<const StructType*> parents;
        types_[i].fingerprint = computeHash(types_[i], parents);
        // Same member layout under two names: decoding cannot tell them apart; the first wins.
        by_fingerprint_.emplace(types_[i].fingerprint, i);
    }
    checker_ = std::make_shared<const Checker>(*this);
}

const Checker& Schema::checker() const {
    if (!checker_) throw SchemaError("schema used before resolve()");
    return *checker_;
}

const StructType* Schema::find(const std::string& name) const {
    auto it = by_name_.find(name);
    if (it != by_name_.end()) return &types_[it->second];
    const StructType* found = nullptr;
    for (const StructType& t : types_) {
        if (t.name == name) {
            if (found != nullptr) return nullptr;  // ambiguous short name
            found = &t;
        }
    }
    return found;
}

const StructType* Schema::findByFingerprint(uint64_t fingerprint) const {
    auto it = by_fingerprint_.find(fingerprint);
    return it == by_fingerprint_.end() ? nullptr : &types_[it->second];
}

Schema Schema::loadDirectory(const std::filesystem::path& dir) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
        throw SchemaError(dir.string() +
                          ": LCM schema directory not found (set STRIDE_LCM_SCHEMA_DIR or "
                          "--schema-dir to the folder of the .lcm files)");
    }
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.is_regular_file() && e.path().extension() == ".lcm") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw SchemaError(dir.string() + ": no .lcm files in the schema directory");
    Schema s;
    for (const auto& f : files) s.addFile(f);
    s.resolve();
    return s;
}

Schema Schema::loadDefault(const std::string& override_dir) {
    return loadDirectory(defaultSchemaDirectory(override_dir));
}

std::filesystem::path defaultSchemaDirectory(const std::string& override_dir) {
    if (!override_dir.empty()) return override_dir;
    if (const char* env = std::getenv("STRIDE_LCM_SCHEMA_DIR"); env != nullptr && *env != '\0')
        return env;
    return STRIDE_LCMSCHEMA_DEFAULT_DIR;
}

}  // namespace stride::lcmschema
