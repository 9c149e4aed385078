#include "stride/lcmschema/check.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <map>

namespace stride::lcmschema {

namespace {

constexpr uint64_t kMaxElements = uint64_t{1} << 24;  // per array; also bounds the loops
constexpr int kMaxDepth = 32;                         // nested structs (recursive types)

// The walk over one message: a cursor into the datagram and the first problem found.
class Walk {
  public:
    Walk(const std::vector<Checker::Table>& tables, const uint8_t* d, std::size_t n,
         const std::function<void(const Slot&)>* on_slot)
        : tables_(tables), d_(d), n_(n), on_slot_(on_slot) {}

    CheckResult result;
    std::size_t pos = 0;

    bool fail(Verdict v, const char* problem, std::size_t at, const std::string& member) {
        // Structure first: a later structural problem wins over an earlier number problem.
        if (result.verdict == Verdict::Malformed) return false;
        if (v != Verdict::Malformed && result.verdict != Verdict::Ok) return true;
        result.verdict = v;
        result.problem = problem;
        result.offset = at;
        result.member = member;
        return v != Verdict::Malformed;  // keep walking after a number problem
    }

    // Reads `bytes` big-endian at pos, or fails as truncated.
    bool read(std::size_t bytes, uint64_t& v, const std::string& member) {
        if (bytes > n_ - pos) return fail(Verdict::Malformed, "truncated", pos, member);
        v = 0;
        for (std::size_t i = 0; i < bytes; ++i) v = (v << 8) | d_[pos + i];
        return true;
    }
    void slot(std::size_t size, Kind k, SlotRole role) {
        if (on_slot_ != nullptr) (*on_slot_)(Slot{pos, size, k, role});
    }

    bool primitive(const Checker::Row& r, const std::string& member) {
        uint64_t v = 0;
        if (r.kind == Kind::String) {
            if (!read(4, v, member)) return false;
            const auto len = static_cast<int32_t>(static_cast<uint32_t>(v));
            slot(4, Kind::Int32, SlotRole::StringLength);
            if (len < 1) return fail(Verdict::Malformed, "string length < 1", pos, member);
            if (static_cast<std::size_t>(len) > n_ - pos - 4)
                return fail(Verdict::Malformed, "string longer than the bytes left", pos, member);
            pos += 4;
            if (d_[pos + static_cast<std::size_t>(len) - 1] != 0)
                return fail(Verdict::Malformed, "string not NUL-terminated", pos, member);
            slot(static_cast<std::size_t>(len), Kind::String, SlotRole::StringBody);
            pos += static_cast<std::size_t>(len);
            return true;
        }
        if (!read(r.wire_size, v, member)) return false;
        slot(r.wire_size, r.kind, r.is_size ? SlotRole::ArraySize : SlotRole::Value);
        const std::size_t at = pos;
        pos += r.wire_size;
        double x = 0.0;
        if (r.kind == Kind::Double) {
            std::memcpy(&x, &v, 8);
        } else if (r.kind == Kind::Float) {
            const auto bits = static_cast<uint32_t>(v);
            float f;
            std::memcpy(&f, &bits, 4);
            x = f;
        } else {
            return true;
        }
        if (!std::isfinite(x)) return fail(Verdict::NotFinite, "not finite", at, member);
        if (std::fabs(x) > kMaxMagnitude) return fail(Verdict::Huge, "huge value", at, member);
        return true;
    }

    bool element(const Checker::Row& r, const std::string& member, int depth) {
        if (r.kind == Kind::Struct) return structure(static_cast<std::size_t>(r.sub), depth + 1);
        return primitive(r, member);
    }

    bool structure(std::size_t table, int depth) {
        if (depth > kMaxDepth) return fail(Verdict::Malformed, "nesting too deep", pos, "");
        const auto& rows = tables_[table].rows;
        std::array<int64_t, Checker::kMaxMembers> ints{};
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const Checker::Row& r = rows[i];
            if (r.dims.empty()) {
                if (r.scalar_int) {
                    const std::size_t at = pos;
                    uint64_t v = 0;
                    if (!read(r.wire_size, v, r.name)) return false;
                    // Sign-extend: sizes are signed in LCM (int8/16/32/64).
                    const int shift = 64 - 8 * static_cast<int>(r.wire_size);
                    ints[i] = static_cast<int64_t>(v << shift) >> shift;
                    pos = at;
                }
                if (!element(r, r.name, depth)) return false;
                continue;
            }
            uint64_t count = 1;
            for (const Checker::Dim& dim : r.dims) {
                int64_t n = dim.fixed;
                if (dim.variable) {
                    n = ints[dim.size_member];
                    if (n < 0) return fail(Verdict::Malformed, "negative array size", pos, r.name);
                }
                const auto un = static_cast<uint64_t>(n);
                count = un == 0 ? 0 : (count > kMaxElements / un ? kMaxElements + 1 : count * un);
            }
            const std::size_t min_size =
                r.kind == Kind::Struct
                    ? tables_[static_cast<std::size_t>(r.sub)].rows.empty() ? 0 : 1
                    : r.wire_size;
            if (count > kMaxElements || (min_size > 0 && count > (n_ - pos) / min_size))
                return fail(Verdict::Malformed, "array larger than the bytes left", pos, r.name);
            if (r.kind == Kind::Byte || r.kind == Kind::Int8 || r.kind == Kind::Boolean ||
                r.kind == Kind::Int16 || r.kind == Kind::Int32 || r.kind == Kind::Int64) {
                // Integers carry no number check: step over the block at once.
                if (on_slot_ != nullptr) {
                    for (uint64_t k = 0; k < count; ++k) {
                        slot(r.wire_size, r.kind, SlotRole::Value);
                        pos += r.wire_size;
                    }
                } else {
                    pos += static_cast<std::size_t>(count) * r.wire_size;
                }
                continue;
            }
            for (uint64_t k = 0; k < count; ++k) {
                if (!element(r, r.name, depth)) return false;
            }
        }
        return true;
    }

    std::size_t size() const { return n_; }

  private:
    const std::vector<Checker::Table>& tables_;
    const uint8_t* d_;
    std::size_t n_;
    const std::function<void(const Slot&)>* on_slot_;
};

}  // namespace

std::size_t wireSize(Kind k) {
    switch (k) {
        case Kind::Int8:
        case Kind::Boolean:
        case Kind::Byte:
            return 1;
        case Kind::Int16:
            return 2;
        case Kind::Int32:
        case Kind::Float:
            return 4;
        case Kind::Int64:
        case Kind::Double:
            return 8;
        case Kind::String:
            return 5;  // the smallest string: a length of 1 and the NUL
        case Kind::Struct:
            return 0;
    }
    return 0;
}

const char* verdictReason(Verdict v) {
    switch (v) {
        case Verdict::Ok:
            return "";
        case Verdict::Malformed:
            return "malformed";
        case Verdict::NotFinite:
            return "nan";
        case Verdict::Huge:
            return "huge";
    }
    return "";
}

std::string CheckResult::describe() const {
    if (ok()) return "ok";
    std::string s =
        std::string(verdictReason(verdict)) + ": " + problem + " at byte " + std::to_string(offset);
    if (!member.empty()) s += " (" + member + ")";
    return s;
}

Checker::Checker(const Schema& schema) {
    const auto& types = schema.types();
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < types.size(); ++i) index[types[i].fullName()] = i;
    tables_.resize(types.size());
    for (std::size_t i = 0; i < types.size(); ++i) {
        const StructType& t = types[i];
        if (t.members.size() > kMaxMembers)
            throw SchemaError(t.file + ": " + t.fullName() + " has more than " +
                              std::to_string(kMaxMembers) + " members");
        Table& tab = tables_[i];
        tab.fingerprint = t.fingerprint;
        tab.name = t.fullName();
        std::map<std::string, std::size_t> member_index;
        for (const Member& m : t.members) {
            Row r;
            r.name = m.name;
            r.kind = m.kind;
            r.wire_size = wireSize(m.kind);
            if (m.kind == Kind::Struct) {
                const StructType* sub = schema.find(m.type_name);
                if (sub == nullptr) throw SchemaError("unknown member type " + m.type_name);
                r.sub = static_cast<int>(index.at(sub->fullName()));
            }
            for (const Dimension& d : m.dims) {
                Dim dim;
                dim.variable = d.variable;
                dim.fixed = d.fixed_size;
                if (d.variable) dim.size_member = member_index.at(d.size);
                r.dims.push_back(dim);
            }
            r.scalar_int = m.dims.empty() && isInteger(m.kind);
            member_index[m.name] = tab.rows.size();
            tab.rows.push_back(std::move(r));
        }
        for (const Row& r : tab.rows)
            for (const Dim& d : r.dims)
                if (d.variable) tab.rows[d.size_member].is_size = true;
    }
}

bool Checker::knows(uint64_t fingerprint) const {
    for (const Table& t : tables_)
        if (t.fingerprint == fingerprint) return true;
    return false;
}

CheckResult Checker::run(uint64_t fingerprint, const void* data, std::size_t len,
                         const std::function<void(const Slot&)>* on_slot) const {
    Walk w(tables_, static_cast<const uint8_t*>(data), len, on_slot);
    std::size_t table = tables_.size();
    for (std::size_t i = 0; i < tables_.size(); ++i) {
        if (tables_[i].fingerprint == fingerprint) table = i;
    }
    if (table == tables_.size()) {
        w.fail(Verdict::Malformed, "type unknown to the checker", 0, "");
        return w.result;
    }
    uint64_t fp = 0;
    if (data == nullptr || !w.read(8, fp, "")) return w.result;
    w.slot(8, Kind::Int64, SlotRole::Fingerprint);
    if (fp != fingerprint) {
        w.fail(Verdict::Malformed, "fingerprint is not the type's", 0, "");
        return w.result;
    }
    w.pos = 8;
    if (!w.structure(table, 0)) return w.result;
    if (w.pos != w.size()) w.fail(Verdict::Malformed, "trailing bytes", w.pos, "");
    return w.result;
}

CheckResult Checker::check(uint64_t fingerprint, const void* data, std::size_t len) const {
    return run(fingerprint, data, len, nullptr);
}

CheckResult Checker::walk(uint64_t fingerprint, const void* data, std::size_t len,
                          const std::function<void(const Slot&)>& on_slot) const {
    return run(fingerprint, data, len, &on_slot);
}

}  // namespace stride::lcmschema
