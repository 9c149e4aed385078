#pragma once
// The one safe way to decode a stride message: the schema's structural check
// (stride/lcmschema/check.hpp, compiled from the .lcm files built into the binary) runs before
// lcm-gen's decoder, and anything that decoder still throws is caught. Used by every process's
// subscriptions (stride::node::Node) and by the tools and tests that read logs.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "stride/lcmschema/check.hpp"
#include "stride/lcmschema/schema.hpp"

namespace stride::lcmtypes {

// (file name, text) of every lcmtypes/*.lcm, generated at build time.
const std::vector<std::pair<const char*, const char*>>& lcmSources();
// The schema parsed from lcmSources(), once.
const lcmschema::Schema& schema();

struct DecodeStatus {
    std::string reason;  // "" decoded; else the reject counter suffix: "malformed", "nan", "huge"
    std::string detail;  // what and where, for logs
    bool ok() const { return reason.empty(); }
};

// Msg's fingerprint, once checked to be a type of the built-in schema (throws SchemaError
// otherwise: call it when subscribing, so a stale build fails at start-up, not in a callback).
template <typename Msg>
uint64_t checkedFingerprint() {
    static const uint64_t fingerprint = [] {
        const auto fp = static_cast<uint64_t>(Msg::getHash());
        if (!schema().checker().knows(fp))
            throw lcmschema::SchemaError(std::string(Msg::getTypeName()) +
                                         ": type not in the built-in schema (rebuild)");
        return fp;
    }();
    return fingerprint;
}

// Checks a datagram as a message of type Msg (fingerprint, every length, numbers finite and not
// huge) and decodes it into `out` only if it passes. Never throws for bad input and never reads
// outside [data, data + len) (the first call of a type not in the schema throws, see
// checkedFingerprint()).
template <typename Msg>
DecodeStatus safeDecode(const void* data, std::size_t len, Msg& out) {
    const lcmschema::CheckResult r = schema().checker().check(checkedFingerprint<Msg>(), data, len);
    if (!r.ok()) return {lcmschema::verdictReason(r.verdict), r.describe()};
    if (len > 0x7fffffffu) return {"malformed", "datagram larger than 2 GiB"};
    try {
        if (out.decode(data, 0, static_cast<int>(len)) < 0)
            return {"malformed", "generated decoder refused a checked message"};
    } catch (const std::exception& e) {
        return {"malformed", std::string("generated decoder threw: ") + e.what()};
    }
    return {};
}

}  // namespace stride::lcmtypes
