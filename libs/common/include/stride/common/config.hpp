#pragma once
// Typed access to YAML configuration with errors that name the file, the key and the reason.
//
// A Config is a view of one YAML mapping (a file, or a section of one). Every key read is
// recorded; finish() rejects keys that were never read, so a misspelt key stops start-up instead of
// being silently ignored.

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace stride::common {

class ConfigError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class Config {
  public:
    // Loads a YAML file; throws ConfigError naming the file on a missing file or a syntax error.
    static Config loadFile(const std::string& path);
    // Parses YAML text; `origin` names it in errors.
    static Config fromString(const std::string& yaml, const std::string& origin = "<string>");
    // Loads `base`, then merges each overlay over it in order: mappings key by key (recursively),
    // any other value (scalar, list) replaced whole. An overlay may add keys the base leaves at
    // their defaults; a misspelt one is still caught by finish(). Errors name every file
    // ("base.yaml + overlay.yaml"); a key that is a mapping in one file and a value in the
    // other is refused.
    static Config loadFiles(const std::string& base, const std::vector<std::string>& overlays);

    // Sub-section; throws if missing (or returns an empty section when optional).
    Config section(const std::string& key) const;
    Config optionalSection(const std::string& key) const;
    bool has(const std::string& key) const;
    // A list of mappings (e.g. scenario events); each item is checked by finish() like a section.
    std::vector<Config> sectionList(const std::string& key) const;

    // Required value.
    template <typename T>
    T get(const std::string& key) const {
        markUsed(key);
        const YAML::Node n = node_[key];
        if (!n) fail(key, "missing required key");
        T v = convert<T>(key, n);
        record(key, v);
        return v;
    }
    // Optional value with a default.
    template <typename T>
    T get(const std::string& key, const T& fallback) const {
        markUsed(key);
        const YAML::Node n = node_[key];
        T v = (!n || n.IsNull()) ? fallback : convert<T>(key, n);
        record(key, v);
        return v;
    }
    // Numeric value that must lie in [lo, hi].
    double getInRange(const std::string& key, double fallback, double lo, double hi) const;
    double getInRange(const std::string& key, double lo, double hi) const;
    // Fixed-size numeric vector.
    std::vector<double> getVector(const std::string& key, std::size_t size,
                                  const std::vector<double>& fallback) const;

    // Throws ConfigError listing every key of this section (recursively, for sections obtained
    // through section()) that was never read.
    void finish() const;

    // Emits the section as YAML text, as written in the file.
    std::string dump() const;
    // Emits every value read so far (file values and defaults alike) as nested YAML: the
    // configuration the process actually runs with.
    std::string dumpResolved() const;
    const std::string& file() const { return state_->file; }
    std::string path(const std::string& key) const;
    const YAML::Node& node() const { return node_; }
    [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

  private:
    struct State {
        std::string file;
        std::set<std::string> used;    // full key paths
        std::set<std::string> opened;  // full paths of sections opened with (optional)section()
        std::map<std::string, YAML::Node> resolved;  // full key path -> value used
    };
    template <typename T>
    void record(const std::string& key, const T& v) const {
        state_->resolved[path(key)] = YAML::Node(v);
    }
    Config(YAML::Node node, std::shared_ptr<State> state, std::string prefix);
    // The whole configuration from its top-level mapping; `origin` names it in errors.
    static Config fromRoot(YAML::Node root, const std::string& origin);
    void markUsed(const std::string& key) const;
    template <typename T>
    T convert(const std::string& key, const YAML::Node& n) const {
        try {
            T v = n.as<T>();
            if constexpr (std::is_floating_point_v<T>) {
                if (!std::isfinite(v)) fail(key, "value must be finite");
            }
            return v;
        } catch (const YAML::Exception&) {
            fail(key, "cannot read '" + YAML::Dump(n) + "' as the expected type");
        }
    }
    void collectUnused(const YAML::Node& n, const std::string& prefix,
                       std::vector<std::string>& out) const;

    YAML::Node node_;
    std::shared_ptr<State> state_;
    std::string prefix_;  // "a.b." for nested sections
};

}  // namespace stride::common
