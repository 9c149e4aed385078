#include "stride/common/config.hpp"

#include <fstream>
#include <sstream>

namespace stride::common {

Config::Config(YAML::Node node, std::shared_ptr<State> state, std::string prefix)
    : node_(std::move(node)), state_(std::move(state)), prefix_(std::move(prefix)) {}

namespace {
std::string readText(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw ConfigError(path + ": cannot open configuration file (check the path)");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The top-level mapping of a YAML text (an empty text is an empty mapping).
YAML::Node parseRoot(const std::string& yaml, const std::string& origin) {
    YAML::Node root;
    try {
        root = YAML::Load(yaml);
    } catch (const YAML::Exception& e) {
        throw ConfigError(origin + ": YAML syntax error at line " +
                          std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw ConfigError(origin + ": top level must be a mapping of keys");
    return root;
}

// Merges `overlay` into `base` (both mappings); `where` is the key path for errors.
void mergeInto(YAML::Node base, const YAML::Node& overlay, const std::string& where,
               const std::string& overlay_file) {
    for (const auto& kv : overlay) {
        const std::string key = kv.first.as<std::string>();
        const std::string path = where.empty() ? key : where + "." + key;
        YAML::Node target = base[key];
        const bool base_map = target && target.IsMap();
        if (base_map && kv.second.IsMap()) {
            mergeInto(target, kv.second, path, overlay_file);
        } else if (base_map || (target && !target.IsNull() && kv.second.IsMap())) {
            throw ConfigError(overlay_file + ": key '" + path +
                              "': a mapping in one file and a value in the other: overlay a "
                              "section with a section, a value with a value");
        } else {
            base[key] = YAML::Clone(kv.second);
        }
    }
}
}  // namespace

Config Config::fromRoot(YAML::Node root, const std::string& origin) {
    auto state = std::make_shared<State>();
    state->file = origin;
    return Config(std::move(root), state, "");
}

Config Config::loadFile(const std::string& path) {
    return fromString(readText(path), path);
}

Config Config::loadFiles(const std::string& base, const std::vector<std::string>& overlays) {
    YAML::Node root = parseRoot(readText(base), base);
    std::string origin = base;
    for (const auto& o : overlays) {
        mergeInto(root, parseRoot(readText(o), o), "", o);
        origin += " + " + o;
    }
    return fromRoot(root, origin);
}

Config Config::fromString(const std::string& yaml, const std::string& origin) {
    return fromRoot(parseRoot(yaml, origin), origin);
}

std::string Config::path(const std::string& key) const {
    return prefix_ + key;
}

void Config::fail(const std::string& key, const std::string& reason) const {
    throw ConfigError(state_->file + ": key '" + path(key) + "': " + reason);
}

void Config::markUsed(const std::string& key) const {
    state_->used.insert(path(key));
}

bool Config::has(const std::string& key) const {
    return static_cast<bool>(node_[key]);
}

Config Config::section(const std::string& key) const {
    markUsed(key);
    const YAML::Node n = node_[key];
    if (!n) fail(key, "missing required section");
    if (!n.IsMap()) fail(key, "must be a mapping of keys");
    state_->opened.insert(path(key));
    return Config(n, state_, path(key) + ".");
}

Config Config::optionalSection(const std::string& key) const {
    markUsed(key);
    const YAML::Node n = node_[key];
    if (!n || n.IsNull()) return Config(YAML::Node(YAML::NodeType::Map), state_, path(key) + ".");
    if (!n.IsMap()) fail(key, "must be a mapping of keys");
    state_->opened.insert(path(key));
    return Config(n, state_, path(key) + ".");
}

std::vector<Config> Config::sectionList(const std::string& key) const {
    markUsed(key);
    std::vector<Config> out;
    const YAML::Node n = node_[key];
    if (!n || n.IsNull()) return out;
    if (!n.IsSequence()) fail(key, "must be a list");
    for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string item = key + "[" + std::to_string(i) + "]";
        if (!n[i].IsMap()) fail(item, "must be a mapping of keys");
        markUsed(item);
        out.push_back(Config(n[i], state_, path(item) + "."));
    }
    return out;
}

double Config::getInRange(const std::string& key, double fallback, double lo, double hi) const {
    const double v = get<double>(key, fallback);
    if (v < lo || v > hi) {
        std::ostringstream os;
        os << "value " << v << " out of range [" << lo << ", " << hi << "]";
        fail(key, os.str());
    }
    return v;
}

double Config::getInRange(const std::string& key, double lo, double hi) const {
    if (!node_[key]) {
        markUsed(key);
        fail(key, "missing required key");
    }
    return getInRange(key, 0.0, lo, hi);
}

std::vector<double> Config::getVector(const std::string& key, std::size_t size,
                                      const std::vector<double>& fallback) const {
    auto v = get<std::vector<double>>(key, fallback);
    if (v.size() != size) {
        fail(key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
    }
    for (double x : v) {
        if (!std::isfinite(x)) fail(key, "values must be finite");
    }
    return v;
}

void Config::collectUnused(const YAML::Node& n, const std::string& prefix,
                           std::vector<std::string>& out) const {
    for (const auto& kv : n) {
        const std::string key = prefix + kv.first.as<std::string>();
        if (!state_->used.count(key)) {
            out.push_back(key);
            continue;
        }
        if (kv.second.IsSequence()) {
            for (std::size_t i = 0; i < kv.second.size(); ++i) {
                const std::string item = key + "[" + std::to_string(i) + "]";
                if (kv.second[i].IsMap() && state_->used.count(item)) {
                    collectUnused(kv.second[i], item + ".", out);
                }
            }
        } else if (kv.second.IsMap()) {
            // Only descend into sections that were opened as sections; a map read as a whole
            // value (e.g. get<std::map>) counts as used entirely.
            bool opened_as_section = state_->opened.count(key) > 0;
            for (const auto& u : state_->used) {
                if (u.rfind(key + ".", 0) == 0) opened_as_section = true;
            }
            if (opened_as_section) collectUnused(kv.second, key + ".", out);
        }
    }
}

void Config::finish() const {
    std::vector<std::string> unused;
    collectUnused(node_, prefix_, unused);
    if (!unused.empty()) {
        std::string msg = state_->file + ": unknown key";
        msg += unused.size() > 1 ? "s " : " ";
        for (std::size_t i = 0; i < unused.size(); ++i) {
            msg += (i ? ", '" : "'") + unused[i] + "'";
        }
        msg += " (misspelt, or not used by this process; remove it or fix the name)";
        throw ConfigError(msg);
    }
}

std::string Config::dump() const {
    YAML::Emitter out;
    out << node_;
    return out.c_str();
}

}  // namespace stride::common

namespace stride::common {

std::string Config::dumpResolved() const {
    YAML::Node root(YAML::NodeType::Map);
    for (const auto& [full, value] : state_->resolved) {
        if (full.rfind(prefix_, 0) != 0) continue;
        std::string rest = full.substr(prefix_.size());
        // Walk/create the nested maps of "a.b.c". yaml-cpp nodes are handles, so a chain of
        // operator[] on copies writes into the shared tree.
        std::vector<std::string> parts;
        std::size_t start = 0;
        for (std::size_t dot; (dot = rest.find('.', start)) != std::string::npos; start = dot + 1) {
            parts.push_back(rest.substr(start, dot - start));
        }
        parts.push_back(rest.substr(start));
        std::vector<YAML::Node> chain{root};
        for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
            YAML::Node child = chain.back()[parts[i]];
            if (!child.IsMap()) {
                chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
                child = chain.back()[parts[i]];
            }
            chain.push_back(child);
        }
        chain.back()[parts.back()] = value;
    }
    YAML::Emitter out;
    out << root;
    return std::string(out.c_str()) + "\n";
}

}  // namespace stride::common
