#include "stride/logexport/lcmlog.hpp"

#include <algorithm>
#include <cstring>
#include <ostream>
#include <unordered_map>

#include "stride/lcmschema/codec.hpp"

namespace stride::logexport {

namespace {

constexpr uint32_t kSync = 0xEDA1DA01u;
constexpr uint32_t kMaxChannel = 1024;   // LCM allows 63; anything far above is damage
constexpr uint32_t kMaxData = 1u << 28;  // LCM_MAX_MESSAGE_SIZE

uint64_t be(const uint8_t* p, int n) {
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
    return v;
}
void putBE(std::vector<uint8_t>& out, uint64_t v, int n) {
    for (int i = n - 1; i >= 0; --i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

std::string hexFingerprint(uint64_t fp) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "?0x%016llx", static_cast<unsigned long long>(fp));
    return buf;
}

// Type name of an encoded message, and its utime when the type starts with `int64_t utime`.
struct TypeInfo {
    std::string name;
    bool has_utime = false;
};

class TypeCache {
  public:
    explicit TypeCache(const lcmschema::Schema* s) : schema_(s) {}
    const TypeInfo& get(const std::vector<uint8_t>& data) {
        if (data.size() < 8) return short_;
        const uint64_t fp = be(data.data(), 8);
        auto it = cache_.find(fp);
        if (it != cache_.end()) return it->second;
        TypeInfo ti;
        const lcmschema::StructType* t = schema_ ? schema_->findByFingerprint(fp) : nullptr;
        if (t != nullptr) {
            ti.name = t->fullName();
            ti.has_utime = !t->members.empty() && t->members[0].name == "utime" &&
                           t->members[0].kind == lcmschema::Kind::Int64 &&
                           t->members[0].dims.empty();
        } else {
            ti.name = hexFingerprint(fp);
        }
        return cache_.emplace(fp, ti).first->second;
    }

  private:
    const lcmschema::Schema* schema_;
    std::unordered_map<uint64_t, TypeInfo> cache_;
    TypeInfo short_{"?short", false};
};

}  // namespace

LogReader::LogReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw LogError(path + ": cannot open log file");
}

bool LogReader::readExact(void* dst, std::size_t n) {
    in_.read(static_cast<char*>(dst), static_cast<std::streamsize>(n));
    return static_cast<std::size_t>(in_.gcount()) == n;
}

bool LogReader::next(LogEvent& ev) {
    uint8_t h[28];
    std::size_t have = 0;
    while (true) {
        if (!readExact(h + have, 28 - have)) {
            const auto got = have + static_cast<std::size_t>(in_.gcount());
            if (got > 0) truncated_ = true;
            return false;
        }
        if (be(h, 4) == kSync) {
            const auto clen = static_cast<uint32_t>(be(h + 20, 4));
            const auto dlen = static_cast<uint32_t>(be(h + 24, 4));
            if (clen <= kMaxChannel && dlen <= kMaxData) {
                ev.event_number = static_cast<int64_t>(be(h + 4, 8));
                ev.timestamp_us = static_cast<int64_t>(be(h + 12, 8));
                ev.channel.resize(clen);
                ev.data.resize(dlen);
                if (!readExact(ev.channel.data(), clen) || !readExact(ev.data.data(), dlen)) {
                    truncated_ = true;
                    return false;
                }
                return true;
            }
        }
        // Not a valid header: drop one byte and look for the next sync word.
        std::memmove(h, h + 1, 27);
        have = 27;
        ++skipped_;
    }
}

LogWriter::LogWriter(const std::string& path) : out_(path, std::ios::binary | std::ios::trunc) {
    if (!out_) throw LogError(path + ": cannot create log file");
}

void LogWriter::write(int64_t timestamp_us, const std::string& channel, const void* data,
                      std::size_t len) {
    std::vector<uint8_t> h;
    putBE(h, kSync, 4);
    putBE(h, static_cast<uint64_t>(next_event_++), 8);
    putBE(h, static_cast<uint64_t>(timestamp_us), 8);
    putBE(h, channel.size(), 4);
    putBE(h, len, 4);
    out_.write(reinterpret_cast<const char*>(h.data()), static_cast<std::streamsize>(h.size()));
    out_.write(channel.data(), static_cast<std::streamsize>(channel.size()));
    out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(len));
    out_.flush();
}

double ChannelStats::rateFromUtime() const {
    if (utime_count < 2 || last_utime <= first_utime) return 0.0;
    return static_cast<double>(utime_count - 1) /
           (static_cast<double>(last_utime - first_utime) * 1e-6);
}

double ChannelStats::rateFromLog() const {
    if (count < 2 || last_log_us <= first_log_us) return 0.0;
    return static_cast<double>(count - 1) /
           (static_cast<double>(last_log_us - first_log_us) * 1e-6);
}

LogStats computeLogStats(const std::string& path, const lcmschema::Schema* schema) {
    LogReader r(path);
    LogStats st;
    TypeCache types(schema);
    LogEvent ev;
    while (r.next(ev)) {
        if (st.events == 0) st.first_log_us = ev.timestamp_us;
        st.last_log_us = ev.timestamp_us;
        ++st.events;
        ChannelStats& c = st.channels[ev.channel];
        const TypeInfo& ti = types.get(ev.data);
        if (c.count == 0) {
            c.channel = ev.channel;
            c.first_log_us = ev.timestamp_us;
            c.type = ti.name;
        } else if (c.type != ti.name) {
            c.mixed_types = true;
        }
        ++c.count;
        c.bytes += static_cast<int64_t>(ev.data.size());
        c.last_log_us = ev.timestamp_us;
        if (ti.has_utime && ev.data.size() >= 16) {
            const auto u = static_cast<int64_t>(be(ev.data.data() + 8, 8));
            if (c.utime_count == 0) {
                c.first_utime = c.min_utime = c.max_utime = u;
            }
            c.last_utime = u;
            c.min_utime = std::min(c.min_utime, u);
            c.max_utime = std::max(c.max_utime, u);
            ++c.utime_count;
        }
    }
    st.truncated = r.truncated();
    st.skipped_bytes = r.skippedBytes();
    return st;
}

std::string csvEscape(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

CsvResult exportCsv(const std::string& log_path, const std::string& channel,
                    const lcmschema::Schema& schema, std::ostream& out) {
    CsvResult res;
    const lcmschema::StructType* type = nullptr;
    // Pass 1: the channel's type and the union of the flattened field names in schema order.
    // Every message's names are a subsequence of the order with the largest arrays, so inserting
    // each new name right after its predecessor keeps that order.
    std::vector<std::string> cols;
    std::unordered_map<std::string, std::size_t> known;
    {
        LogReader r(log_path);
        LogEvent ev;
        bool seen = false;
        while (r.next(ev)) {
            if (ev.channel != channel) continue;
            seen = true;
            lcmschema::Decoded d;
            try {
                d = type ? lcmschema::decodeAs(schema, *type, ev.data.data(), ev.data.size())
                         : lcmschema::decode(schema, ev.data.data(), ev.data.size());
            } catch (const lcmschema::DecodeError&) {
                continue;
            }
            type = d.type;
            std::size_t insert_at = 0;
            for (const auto& f : d.fields) {
                auto it = known.find(f.name);
                if (it == known.end()) {
                    cols.insert(cols.begin() + static_cast<std::ptrdiff_t>(insert_at), f.name);
                    for (auto& [n, i] : known)
                        if (i >= insert_at) ++i;
                    known[f.name] = insert_at;
                    ++insert_at;
                } else {
                    insert_at = it->second + 1;
                }
            }
        }
        if (!seen) throw LogError(log_path + ": no message on channel '" + channel + "'");
        if (type == nullptr)
            throw LogError(log_path + ": no message on channel '" + channel +
                           "' could be decoded with the schema (unknown type or damaged data)");
    }
    res.type = type->fullName();
    res.columns = cols;
    out << "log_utime";
    for (const auto& c : cols) out << ',' << csvEscape(c);
    out << '\n';
    // Pass 2: one row per message.
    LogReader r(log_path);
    LogEvent ev;
    std::vector<std::string> cells(cols.size());
    while (r.next(ev)) {
        if (ev.channel != channel) continue;
        if (ev.data.size() >= 8 && be(ev.data.data(), 8) != type->fingerprint) {
            ++res.other_type;
            continue;
        }
        lcmschema::Decoded d;
        try {
            d = lcmschema::decodeAs(schema, *type, ev.data.data(), ev.data.size());
        } catch (const lcmschema::DecodeError&) {
            ++res.undecodable;
            continue;
        }
        std::fill(cells.begin(), cells.end(), std::string());
        for (const auto& f : d.fields) cells[known.at(f.name)] = lcmschema::formatValue(f);
        out << ev.timestamp_us;
        for (const auto& c : cells) out << ',' << csvEscape(c);
        out << '\n';
        ++res.rows;
    }
    return res;
}

}  // namespace stride::logexport
