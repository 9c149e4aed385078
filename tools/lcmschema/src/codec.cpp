#include "stride/lcmschema/codec.hpp"

#include "stride/lcmschema/check.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>

namespace stride::lcmschema {

namespace {

std::string hex64(uint64_t v) {
    char buf[19];
    std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
    return buf;
}

class Reader {
  public:
    Reader(const uint8_t* d, std::size_t n) : d_(d), n_(n) {}
    std::size_t pos() const { return pos_; }
    std::size_t remaining() const { return n_ - pos_; }
    uint64_t readBE(std::size_t bytes, const std::string& what) {
        need(bytes, what);
        uint64_t v = 0;
        for (std::size_t i = 0; i < bytes; ++i) v = (v << 8) | d_[pos_ + i];
        pos_ += bytes;
        return v;
    }
    std::string readString(const std::string& what) {
        const auto len = static_cast<int32_t>(readBE(4, what));
        if (len <= 0)
            throw DecodeError("string " + what + ": length " + std::to_string(len) + " at byte " +
                              std::to_string(pos_ - 4) + " (must be >= 1)");
        need(static_cast<std::size_t>(len), what);
        std::string s(reinterpret_cast<const char*>(d_ + pos_), static_cast<std::size_t>(len) - 1);
        pos_ += static_cast<std::size_t>(len);
        return s;
    }

  private:
    void need(std::size_t bytes, const std::string& what) const {
        if (bytes > n_ - pos_)
            throw DecodeError("message truncated: " + what + " needs " + std::to_string(bytes) +
                              " bytes at byte " + std::to_string(pos_) + ", only " +
                              std::to_string(n_ - pos_) + " left");
    }
    const uint8_t* d_;
    std::size_t n_;
    std::size_t pos_ = 0;
};

class Writer {
  public:
    void writeBE(uint64_t v, std::size_t bytes) {
        for (std::size_t i = 0; i < bytes; ++i)
            out.push_back(static_cast<uint8_t>(v >> (8 * (bytes - 1 - i))));
    }
    std::vector<uint8_t> out;
};

// Calls fn(suffix) for every element of an array with sizes `sizes` in row-major order, where
// suffix is "[i][j]...".
template <typename Fn>
void forEachIndex(const std::vector<int64_t>& sizes, Fn&& fn) {
    std::vector<int64_t> idx(sizes.size(), 0);
    for (int64_t s : sizes)
        if (s == 0) return;
    while (true) {
        std::string suffix;
        for (int64_t i : idx) suffix += "[" + std::to_string(i) + "]";
        fn(suffix);
        std::size_t d = sizes.size();
        while (d > 0) {
            --d;
            if (++idx[d] < sizes[d]) break;
            idx[d] = 0;
            if (d == 0) return;
        }
    }
}

class Decoder {
  public:
    Decoder(const Schema& s, Reader& r, std::vector<Field>& out) : schema_(s), r_(r), out_(out) {}

    void decodeStruct(const StructType& t, const std::string& prefix, int depth) {
        if (depth > 32)
            throw DecodeError("struct nesting deeper than 32 levels in " + t.fullName());
        std::map<std::string, int64_t> ints;  // scalar integer members: array sizes
        for (const Member& m : t.members) {
            std::vector<int64_t> sizes;
            uint64_t count = 1;  // saturates at 2^40: only used to reject absurd sizes
            for (const Dimension& d : m.dims) {
                int64_t n = d.fixed_size;
                if (d.variable) {
                    n = ints.at(d.size);
                    if (n < 0)
                        throw DecodeError("array " + prefix + m.name + ": negative size " +
                                          std::to_string(n) + " in member " + prefix + d.size);
                }
                sizes.push_back(n);
                const auto un = static_cast<uint64_t>(n);
                count = (un == 0)
                            ? 0
                            : (count > (uint64_t{1} << 40) / un ? (uint64_t{1} << 40) : count * un);
            }
            // Reject sizes that cannot fit in the bytes left before looping (untrusted input).
            const uint64_t min_size = wireSize(m.kind);
            if (min_size > 0 && count > r_.remaining() / min_size)
                throw DecodeError("array " + prefix + m.name + " of " + std::to_string(count) +
                                  " elements does not fit in the " +
                                  std::to_string(r_.remaining()) + " bytes left");
            if (count > (uint64_t{1} << 24))
                throw DecodeError("array " + prefix + m.name + " has " + std::to_string(count) +
                                  " elements");
            if (m.dims.empty()) {
                decodeElement(m, prefix + m.name, depth);
                if (isInteger(m.kind)) ints[m.name] = std::get<int64_t>(out_.back().value);
            } else {
                forEachIndex(sizes, [&](const std::string& suffix) {
                    decodeElement(m, prefix + m.name + suffix, depth);
                });
            }
        }
    }

  private:
    void decodeElement(const Member& m, const std::string& name, int depth) {
        if (m.kind == Kind::Struct) {
            const StructType* sub = schema_.find(m.type_name);
            if (sub == nullptr) throw DecodeError("unknown member type " + m.type_name);
            decodeStruct(*sub, name + ".", depth + 1);
            return;
        }
        Field f;
        f.name = name;
        f.kind = m.kind;
        switch (m.kind) {
            case Kind::Int8:
            case Kind::Boolean:
                f.value = static_cast<int64_t>(static_cast<int8_t>(r_.readBE(1, name)));
                break;
            case Kind::Byte:
                f.value = static_cast<int64_t>(r_.readBE(1, name));
                break;
            case Kind::Int16:
                f.value = static_cast<int64_t>(static_cast<int16_t>(r_.readBE(2, name)));
                break;
            case Kind::Int32:
                f.value = static_cast<int64_t>(static_cast<int32_t>(r_.readBE(4, name)));
                break;
            case Kind::Int64:
                f.value = static_cast<int64_t>(r_.readBE(8, name));
                break;
            case Kind::Float: {
                const auto bits = static_cast<uint32_t>(r_.readBE(4, name));
                float x;
                std::memcpy(&x, &bits, 4);
                f.value = static_cast<double>(x);
                break;
            }
            case Kind::Double: {
                const uint64_t bits = r_.readBE(8, name);
                double x;
                std::memcpy(&x, &bits, 8);
                f.value = x;
                break;
            }
            case Kind::String:
                f.value = r_.readString(name);
                break;
            case Kind::Struct:
                break;
        }
        out_.push_back(std::move(f));
    }

    const Schema& schema_;
    Reader& r_;
    std::vector<Field>& out_;
};

class Encoder {
  public:
    Encoder(const Schema& s, const std::vector<Field>& in, Writer& w)
        : schema_(s), in_(in), w_(w) {}

    void encodeStruct(const StructType& t, const std::string& prefix, int depth) {
        if (depth > 32)
            throw EncodeError("struct nesting deeper than 32 levels in " + t.fullName());
        std::map<std::string, int64_t> ints;
        for (const Member& m : t.members) {
            std::vector<int64_t> sizes;
            for (const Dimension& d : m.dims) {
                int64_t n = d.variable ? ints.at(d.size) : d.fixed_size;
                if (n < 0)
                    throw EncodeError("array " + prefix + m.name + ": negative size in " + d.size);
                sizes.push_back(n);
            }
            if (m.dims.empty()) {
                encodeElement(m, prefix + m.name, depth);
                if (isInteger(m.kind)) ints[m.name] = std::get<int64_t>(in_[pos_ - 1].value);
            } else {
                forEachIndex(sizes, [&](const std::string& suffix) {
                    encodeElement(m, prefix + m.name + suffix, depth);
                });
            }
        }
    }
    std::size_t used() const { return pos_; }

  private:
    void encodeElement(const Member& m, const std::string& name, int depth) {
        if (m.kind == Kind::Struct) {
            const StructType* sub = schema_.find(m.type_name);
            if (sub == nullptr) throw EncodeError("unknown member type " + m.type_name);
            encodeStruct(*sub, name + ".", depth + 1);
            return;
        }
        if (pos_ >= in_.size()) throw EncodeError("missing value for field " + name);
        const Field& f = in_[pos_++];
        if (f.name != name)
            throw EncodeError("field " + std::to_string(pos_ - 1) + " is '" + f.name +
                              "', expected '" + name + "'");
        const bool is_int = std::holds_alternative<int64_t>(f.value);
        const bool is_real = std::holds_alternative<double>(f.value);
        auto asInt = [&]() -> int64_t {
            if (is_int) return std::get<int64_t>(f.value);
            if (is_real) return static_cast<int64_t>(std::get<double>(f.value));
            throw EncodeError("field " + name + " needs a number");
        };
        auto asReal = [&]() -> double {
            if (is_real) return std::get<double>(f.value);
            if (is_int) return static_cast<double>(std::get<int64_t>(f.value));
            throw EncodeError("field " + name + " needs a number");
        };
        switch (m.kind) {
            case Kind::Int8:
            case Kind::Boolean:
            case Kind::Byte:
                w_.writeBE(static_cast<uint64_t>(asInt()) & 0xff, 1);
                break;
            case Kind::Int16:
                w_.writeBE(static_cast<uint64_t>(asInt()) & 0xffff, 2);
                break;
            case Kind::Int32:
                w_.writeBE(static_cast<uint64_t>(asInt()) & 0xffffffffu, 4);
                break;
            case Kind::Int64:
                w_.writeBE(static_cast<uint64_t>(asInt()), 8);
                break;
            case Kind::Float: {
                const auto x = static_cast<float>(asReal());
                uint32_t bits;
                std::memcpy(&bits, &x, 4);
                w_.writeBE(bits, 4);
                break;
            }
            case Kind::Double: {
                const double x = asReal();
                uint64_t bits;
                std::memcpy(&bits, &x, 8);
                w_.writeBE(bits, 8);
                break;
            }
            case Kind::String: {
                if (!std::holds_alternative<std::string>(f.value))
                    throw EncodeError("field " + name + " needs a string");
                const std::string& s = std::get<std::string>(f.value);
                w_.writeBE(s.size() + 1, 4);
                w_.out.insert(w_.out.end(), s.begin(), s.end());
                w_.out.push_back(0);
                break;
            }
            case Kind::Struct:
                break;
        }
    }

    const Schema& schema_;
    const std::vector<Field>& in_;
    Writer& w_;
    std::size_t pos_ = 0;
};

}  // namespace

uint64_t readFingerprint(const void* data, std::size_t len) {
    if (len < 8)
        throw DecodeError("message of " + std::to_string(len) +
                          " bytes is shorter than the 8-byte type fingerprint");
    Reader r(static_cast<const uint8_t*>(data), len);
    return r.readBE(8, "fingerprint");
}

Decoded decodeAs(const Schema& schema, const StructType& type, const void* data, std::size_t len) {
    const uint64_t fp = readFingerprint(data, len);
    if (fp != type.fingerprint)
        throw DecodeError("fingerprint " + hex64(fp) + " is not that of " + type.fullName() + " (" +
                          hex64(type.fingerprint) + ")");
    // The same structural check as every process's subscriptions (numbers are not judged here:
    // tools show NaN and Inf as they were sent).
    const CheckResult check = schema.checker().check(type.fingerprint, data, len);
    if (check.verdict == Verdict::Malformed)
        throw DecodeError(type.fullName() + ": " + check.describe());
    Decoded d;
    d.type = &type;
    Reader r(static_cast<const uint8_t*>(data), len);
    r.readBE(8, "fingerprint");
    Decoder dec(schema, r, d.fields);
    dec.decodeStruct(type, "", 0);
    d.bytes_used = r.pos();
    return d;
}

Decoded decode(const Schema& schema, const void* data, std::size_t len) {
    const uint64_t fp = readFingerprint(data, len);
    const StructType* t = schema.findByFingerprint(fp);
    if (t == nullptr)
        throw DecodeError("unknown type fingerprint " + hex64(fp) +
                          " (not a type of the schema, or the schema is out of date)");
    return decodeAs(schema, *t, data, len);
}

std::vector<uint8_t> encode(const Schema& schema, const StructType& type,
                            const std::vector<Field>& fields) {
    Writer w;
    w.writeBE(type.fingerprint, 8);
    Encoder enc(schema, fields, w);
    enc.encodeStruct(type, "", 0);
    if (enc.used() != fields.size())
        throw EncodeError(std::to_string(fields.size() - enc.used()) +
                          " values left over after encoding " + type.fullName());
    return w.out;
}

std::string formatValue(const Field& f) {
    if (const auto* i = std::get_if<int64_t>(&f.value)) return std::to_string(*i);
    if (const auto* s = std::get_if<std::string>(&f.value)) return *s;
    const double x = std::get<double>(f.value);
    char buf[64];
    std::to_chars_result r;
    if (f.kind == Kind::Float)
        r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(x));
    else
        r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

std::string jsonString(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            o += '\\';
            o += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);
            o += b;
        } else {
            o += c;
        }
    }
    return o + "\"";
}

double toDouble(const Value& v) {
    if (const auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
    if (const auto* d = std::get_if<double>(&v)) return *d;
    return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace stride::lcmschema
