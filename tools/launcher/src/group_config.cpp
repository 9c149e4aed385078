#include "stride/launcher/group_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>

namespace stride::launcher {

namespace {

const std::map<std::string, int>& signalTable() {
    static const std::map<std::string, int> t = {
        {"SIGHUP", SIGHUP},   {"SIGINT", SIGINT},   {"SIGQUIT", SIGQUIT}, {"SIGILL", SIGILL},
        {"SIGTRAP", SIGTRAP}, {"SIGABRT", SIGABRT}, {"SIGBUS", SIGBUS},   {"SIGFPE", SIGFPE},
        {"SIGKILL", SIGKILL}, {"SIGUSR1", SIGUSR1}, {"SIGSEGV", SIGSEGV}, {"SIGUSR2", SIGUSR2},
        {"SIGPIPE", SIGPIPE}, {"SIGALRM", SIGALRM}, {"SIGTERM", SIGTERM}, {"SIGXCPU", SIGXCPU},
        {"SIGSYS", SIGSYS}};
    return t;
}

bool validName(const std::string& s) {
    static const std::regex re("[A-Za-z0-9_][A-Za-z0-9_.-]*");
    return std::regex_match(s, re);
}
bool validVarName(const std::string& s) {
    static const std::regex re("[A-Za-z_][A-Za-z0-9_]*");
    return std::regex_match(s, re);
}

class Ctx {
  public:
    explicit Ctx(std::string file) : file_(std::move(file)) {}
    [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                           const std::string& reason) const {
        std::string where = file_;
        if (n.IsDefined() && n.Mark().line >= 0) where += ":" + std::to_string(n.Mark().line + 1);
        throw GroupConfigError(where + ": " + (key.empty() ? "" : key + ": ") + reason);
    }
    const std::string& file() const { return file_; }

  private:
    std::string file_;
};

class Expander {
  public:
    Expander(const Ctx& ctx, const std::map<std::string, std::string>& sets,
             const std::map<std::string, std::string>& builtins)
        : ctx_(ctx), sets_(sets), builtins_(builtins) {}

    void setRawVars(const std::map<std::string, std::pair<std::string, YAML::Node>>& raw) {
        raw_ = raw;
    }

    // Value of a variable, resolving vars: entries on demand (they may use other variables).
    bool lookup(const std::string& name, std::string& out, const YAML::Node& where,
                const std::string& key) {
        if (auto it = sets_.find(name); it != sets_.end()) {
            out = it->second;
            return true;
        }
        if (auto it = resolved_.find(name); it != resolved_.end()) {
            out = it->second;
            return true;
        }
        if (auto it = raw_.find(name); it != raw_.end()) {
            if (std::find(stack_.begin(), stack_.end(), name) != stack_.end())
                ctx_.fail(it->second.second, "vars." + name,
                          "variable refers to itself (through " + join(stack_) + ")");
            stack_.push_back(name);
            out = expand(it->second.first, it->second.second, "vars." + name);
            stack_.pop_back();
            resolved_[name] = out;
            return true;
        }
        if (auto it = builtins_.find(name); it != builtins_.end()) {
            out = it->second;
            return true;
        }
        if (const char* e = std::getenv(name.c_str())) {
            out = e;
            return true;
        }
        (void)where;
        (void)key;
        return false;
    }

    std::string expand(const std::string& s, const YAML::Node& where, const std::string& key) {
        std::string out;
        for (std::size_t i = 0; i < s.size(); ++i) {
            if (s[i] != '$') {
                out += s[i];
                continue;
            }
            if (i + 1 < s.size() && s[i + 1] == '$') {
                out += '$';
                ++i;
                continue;
            }
            if (i + 1 >= s.size() || s[i + 1] != '{') {
                out += '$';  // plain $X is left to the shell
                continue;
            }
            const std::size_t close = s.find('}', i + 2);
            if (close == std::string::npos) ctx_.fail(where, key, "unterminated ${ in '" + s + "'");
            std::string inner = s.substr(i + 2, close - i - 2);
            std::string name = inner, def;
            bool has_default = false;
            if (auto p = inner.find(":-"); p != std::string::npos) {
                name = inner.substr(0, p);
                def = inner.substr(p + 2);
                has_default = true;
            }
            if (!validVarName(name))
                ctx_.fail(where, key, "bad variable name '" + name + "' in '" + s + "'");
            std::string val;
            if (!lookup(name, val, where, key)) {
                if (!has_default)
                    ctx_.fail(where, key,
                              "undefined variable ${" + name +
                                  "} (define it under vars:, pass --set " + name +
                                  "=VALUE, or set it in the environment)");
                val = expand(def, where, key);
            }
            out += val;
            i = close;
        }
        return out;
    }

    std::map<std::string, std::string> allVars() {
        std::map<std::string, std::string> v;
        for (const auto& [n, raw] : raw_) {
            std::string s;
            lookup(n, s, raw.second, "vars." + n);
            v[n] = s;
        }
        for (const auto& [n, s] : sets_) v[n] = s;
        return v;
    }

  private:
    static std::string join(const std::vector<std::string>& v) {
        std::string s;
        for (const auto& x : v) s += (s.empty() ? "" : " -> ") + x;
        return s;
    }
    const Ctx& ctx_;
    std::map<std::string, std::string> sets_;
    std::map<std::string, std::string> builtins_;
    std::map<std::string, std::pair<std::string, YAML::Node>> raw_;
    std::map<std::string, std::string> resolved_;
    std::vector<std::string> stack_;
};

void checkKeys(const Ctx& ctx, const YAML::Node& map, const std::string& prefix,
               const std::set<std::string>& allowed) {
    for (const auto& kv : map) {
        const std::string k = kv.first.Scalar();
        if (allowed.count(k) == 0) {
            std::string list;
            for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
            ctx.fail(kv.first, prefix + k, "unknown key (allowed: " + list + ")");
        }
    }
}

std::string scalar(const Ctx& ctx, Expander& ex, const YAML::Node& n, const std::string& key) {
    if (!n.IsScalar()) ctx.fail(n, key, "must be a single value (string or number)");
    return ex.expand(n.Scalar(), n, key);
}

bool boolean(const Ctx& ctx, Expander& ex, const YAML::Node& n, const std::string& key) {
    const std::string s = scalar(ctx, ex, n, key);
    if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "False" || s == "no" || s == "off") return false;
    ctx.fail(n, key, "'" + s + "' is not a boolean (true or false)");
}

double number(const Ctx& ctx, Expander& ex, const YAML::Node& n, const std::string& key, double lo,
              double hi) {
    const std::string s = scalar(ctx, ex, n, key);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v))
        ctx.fail(n, key, "'" + s + "' is not a number");
    if (v < lo || v > hi) {
        std::ostringstream o;
        o << "value " << v << " out of range [" << lo << ", " << hi << "]";
        ctx.fail(n, key, o.str());
    }
    return v;
}

int realtimePriority(const Ctx& ctx, Expander& ex, const YAML::Node& n, const std::string& key) {
    const double v = number(ctx, ex, n, key, 0, 99);
    if (v != std::floor(v))
        ctx.fail(n, key, "SCHED_FIFO priority must be a whole number (1 .. 99, 0: off)");
    return static_cast<int>(v);
}

int niceness(const Ctx& ctx, Expander& ex, const YAML::Node& n, const std::string& key) {
    const double v = number(ctx, ex, n, key, -20, 19);
    if (v != std::floor(v)) ctx.fail(n, key, "niceness must be a whole number (-20 .. 19)");
    return static_cast<int>(v);
}

std::map<std::string, std::string> stringMap(const Ctx& ctx, Expander& ex, const YAML::Node& n,
                                             const std::string& key) {
    std::map<std::string, std::string> out;
    if (!n || n.IsNull()) return out;
    if (!n.IsMap()) ctx.fail(n, key, "must be a mapping NAME: VALUE");
    for (const auto& kv : n) {
        const std::string k = kv.first.Scalar();
        if (!validVarName(k)) ctx.fail(kv.first, key + "." + k, "not a valid variable name");
        out[k] = scalar(ctx, ex, kv.second, key + "." + k);
    }
    return out;
}

// Applies one --set: NAME=VALUE (a variable) or a dotted path into the file.
void applySet(const Ctx& ctx, YAML::Node root, const std::string& set,
              std::map<std::string, std::string>& set_vars) {
    const auto eq = set.find('=');
    if (eq == std::string::npos || eq == 0)
        throw GroupConfigError(ctx.file() + ": --set " + set + ": expected KEY=VALUE");
    const std::string key = set.substr(0, eq), value = set.substr(eq + 1);
    std::vector<std::string> path;
    std::stringstream ss(key);
    for (std::string p; std::getline(ss, p, '.');) path.push_back(p);
    if (path.size() == 1) {
        if (!validVarName(key))
            throw GroupConfigError(ctx.file() + ": --set " + set + ": '" + key +
                                   "' is not a valid variable name");
        set_vars[key] = value;
        return;
    }
    if (path[0] == "vars" && path.size() == 2) {
        set_vars[path[1]] = value;
        return;
    }
    YAML::Node v;
    try {
        v = YAML::Load(value);
    } catch (const YAML::Exception&) {
        v = YAML::Node(value);
    }
    YAML::Node cur = root;
    std::size_t i = 0;
    if (path[0] == "processes") {
        if (path.size() < 3)
            throw GroupConfigError(ctx.file() + ": --set " + set +
                                   ": use processes.NAME.KEY=VALUE");
        YAML::Node procs = root["processes"];
        YAML::Node found;
        bool have = false;
        if (procs && procs.IsSequence()) {
            for (std::size_t k = 0; k < procs.size(); ++k) {
                YAML::Node p = procs[k];
                if (p.IsMap() && p["name"] && p["name"].Scalar() == path[1]) {
                    found.reset(p);
                    have = true;
                }
            }
        }
        if (!have)
            throw GroupConfigError(ctx.file() + ": --set " + set + ": no process named '" +
                                   path[1] + "'");
        cur.reset(found);
        i = 2;
    }
    for (; i + 1 < path.size(); ++i) {
        YAML::Node next = cur[path[i]];
        if (!next || next.IsNull()) {
            cur[path[i]] = YAML::Node(YAML::NodeType::Map);
            next.reset(cur[path[i]]);
        }
        if (!next.IsMap())
            throw GroupConfigError(ctx.file() + ": --set " + set + ": '" + path[i] +
                                   "' is not a section");
        cur.reset(next);
    }
    cur[path.back()] = v;
}

}  // namespace

int parseSignal(const std::string& s0) {
    std::string s = s0;
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
    if (!s.empty() &&
        std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); })) {
        const int n = std::atoi(s.c_str());
        return (n >= 1 && n <= 64) ? n : -1;
    }
    if (s.rfind("SIG", 0) != 0) s = "SIG" + s;
    auto it = signalTable().find(s);
    return it == signalTable().end() ? -1 : it->second;
}

std::string signalName(int sig) {
    for (const auto& [n, v] : signalTable())
        if (v == sig) return n;
    return std::to_string(sig);
}

const ProcessConfig* GroupConfig::find(const std::string& name) const {
    for (const auto& p : processes)
        if (p.name == name) return &p;
    return nullptr;
}

GroupConfig parseGroupConfig(const std::string& text, const std::string& origin,
                             const std::map<std::string, std::string>& builtin_vars,
                             const std::vector<std::string>& sets) {
    const Ctx ctx(origin);
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw GroupConfigError(origin + ":" + std::to_string(e.mark.line + 1) +
                               ": YAML syntax error: " + e.msg);
    }
    if (!root.IsMap())
        ctx.fail(root, "", "a group file must be a YAML mapping (group:, processes:)");
    std::map<std::string, std::string> set_vars;
    for (const auto& s : sets) applySet(ctx, root, s, set_vars);

    checkKeys(ctx, root, "", {"group", "vars", "env", "logger", "processes"});
    Expander ex(ctx, set_vars, builtin_vars);
    std::map<std::string, std::pair<std::string, YAML::Node>> raw_vars;
    if (const YAML::Node v = root["vars"]; v && !v.IsNull()) {
        if (!v.IsMap()) ctx.fail(v, "vars", "must be a mapping NAME: VALUE");
        for (const auto& kv : v) {
            const std::string k = kv.first.Scalar();
            if (!validVarName(k)) ctx.fail(kv.first, "vars." + k, "not a valid variable name");
            if (!kv.second.IsScalar()) ctx.fail(kv.second, "vars." + k, "must be a single value");
            raw_vars[k] = {kv.second.Scalar(), kv.second};
        }
    }
    ex.setRawVars(raw_vars);

    GroupConfig cfg;
    cfg.file = origin;
    const YAML::Node g = root["group"];
    if (!g) ctx.fail(root, "group", "missing required key (the group's name)");
    cfg.group = scalar(ctx, ex, g, "group");
    if (!validName(cfg.group))
        ctx.fail(g, "group", "'" + cfg.group + "' is not a valid name ([A-Za-z0-9_.-]+)");
    cfg.vars = ex.allVars();
    cfg.env = stringMap(ctx, ex, root["env"], "env");

    if (const YAML::Node l = root["logger"]; l && !l.IsNull()) {
        if (!l.IsMap()) ctx.fail(l, "logger", "must be a mapping (enabled:, channels:, ...)");
        checkKeys(ctx, l, "logger.",
                  {"enabled", "channels", "file", "quiet_period_s", "stop_timeout_s", "nice",
                   "realtime_priority"});
        if (l["enabled"]) cfg.logger.enabled = boolean(ctx, ex, l["enabled"], "logger.enabled");
        if (l["channels"]) {
            cfg.logger.channels = scalar(ctx, ex, l["channels"], "logger.channels");
            try {
                std::regex re(cfg.logger.channels);
            } catch (const std::regex_error&) {
                ctx.fail(l["channels"], "logger.channels",
                         "'" + cfg.logger.channels + "' is not a valid regular expression");
            }
        }
        if (l["file"]) {
            cfg.logger.file = scalar(ctx, ex, l["file"], "logger.file");
            if (cfg.logger.file.empty()) ctx.fail(l["file"], "logger.file", "must not be empty");
        }
        if (l["quiet_period_s"])
            cfg.logger.quiet_period_s =
                number(ctx, ex, l["quiet_period_s"], "logger.quiet_period_s", 0.0, 60.0);
        if (l["stop_timeout_s"])
            cfg.logger.stop_timeout_s =
                number(ctx, ex, l["stop_timeout_s"], "logger.stop_timeout_s", 0.01, 600.0);
        if (l["nice"]) cfg.logger.nice = niceness(ctx, ex, l["nice"], "logger.nice");
        if (l["realtime_priority"])
            cfg.logger.realtime_priority =
                realtimePriority(ctx, ex, l["realtime_priority"], "logger.realtime_priority");
    }

    const YAML::Node procs = root["processes"];
    if (!procs) ctx.fail(root, "processes", "missing required key (the list of processes)");
    if (!procs.IsSequence())
        ctx.fail(procs, "processes", "must be a list of processes (- name: ...)");
    std::vector<ProcessConfig> list;
    std::map<std::string, YAML::Node> nodes;
    for (std::size_t i = 0; i < procs.size(); ++i) {
        const YAML::Node p = procs[i];
        std::string key = "processes[" + std::to_string(i) + "]";
        if (!p.IsMap()) ctx.fail(p, key, "must be a mapping (name:, exec:, ...)");
        if (p["name"] && p["name"].IsScalar()) key += " (" + p["name"].Scalar() + ")";
        checkKeys(ctx, p, key + ".",
                  {"name", "exec", "respawn", "stop_signal", "stop_timeout_s", "depends_on",
                   "start_delay_s", "env", "cwd", "autostart", "stop_group_on_exit", "essential",
                   "nice", "realtime_priority"});
        ProcessConfig pc;
        if (!p["name"]) ctx.fail(p, key + ".name", "missing required key");
        pc.name = scalar(ctx, ex, p["name"], key + ".name");
        if (!validName(pc.name))
            ctx.fail(p["name"], key + ".name",
                     "'" + pc.name + "' is not a valid name ([A-Za-z0-9_.-]+)");
        if (pc.name == "lcm-logger")
            ctx.fail(p["name"], key + ".name", "'lcm-logger' is reserved for the logger");
        if (nodes.count(pc.name))
            ctx.fail(p["name"], key + ".name",
                     "duplicate process name (first at line " +
                         std::to_string(nodes[pc.name].Mark().line + 1) + ")");
        if (!p["exec"]) ctx.fail(p, key + ".exec", "missing required key (the command line)");
        pc.exec = scalar(ctx, ex, p["exec"], key + ".exec");
        if (pc.exec.find_first_not_of(" \t\n") == std::string::npos)
            ctx.fail(p["exec"], key + ".exec", "empty command");
        if (p["respawn"]) pc.respawn = boolean(ctx, ex, p["respawn"], key + ".respawn");
        if (p["stop_signal"]) {
            const std::string s = scalar(ctx, ex, p["stop_signal"], key + ".stop_signal");
            pc.stop_signal = parseSignal(s);
            if (pc.stop_signal < 0)
                ctx.fail(p["stop_signal"], key + ".stop_signal",
                         "unknown signal '" + s +
                             "' (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, "
                             "SIGUSR2, SIGKILL or a number)");
        }
        if (p["stop_timeout_s"])
            pc.stop_timeout_s =
                number(ctx, ex, p["stop_timeout_s"], key + ".stop_timeout_s", 0.01, 600.0);
        if (p["start_delay_s"])
            pc.start_delay_s =
                number(ctx, ex, p["start_delay_s"], key + ".start_delay_s", 0.0, 600.0);
        if (const YAML::Node d = p["depends_on"]; d && !d.IsNull()) {
            if (d.IsScalar()) {
                pc.depends_on.push_back(scalar(ctx, ex, d, key + ".depends_on"));
            } else if (d.IsSequence()) {
                for (const auto& x : d)
                    pc.depends_on.push_back(scalar(ctx, ex, x, key + ".depends_on"));
            } else {
                ctx.fail(d, key + ".depends_on", "must be a list of process names");
            }
        }
        pc.env = stringMap(ctx, ex, p["env"], key + ".env");
        if (p["cwd"]) pc.cwd = scalar(ctx, ex, p["cwd"], key + ".cwd");
        if (p["autostart"]) pc.autostart = boolean(ctx, ex, p["autostart"], key + ".autostart");
        if (p["stop_group_on_exit"])
            pc.stop_group_on_exit =
                boolean(ctx, ex, p["stop_group_on_exit"], key + ".stop_group_on_exit");
        if (p["essential"]) {
            pc.essential = boolean(ctx, ex, p["essential"], key + ".essential");
            if (pc.essential && pc.respawn)
                ctx.fail(p["essential"], key + ".essential",
                         "an essential process is not respawned: its exit stops the group (set "
                         "respawn: false)");
        }
        if (p["nice"]) pc.nice = niceness(ctx, ex, p["nice"], key + ".nice");
        if (p["realtime_priority"])
            pc.realtime_priority =
                realtimePriority(ctx, ex, p["realtime_priority"], key + ".realtime_priority");
        nodes[pc.name] = p;
        list.push_back(pc);
    }
    if (list.empty()) ctx.fail(procs, "processes", "the group has no process");
    for (const auto& pc : list) {
        const YAML::Node n = nodes[pc.name];
        for (const auto& d : pc.depends_on) {
            if (d == pc.name)
                ctx.fail(n["depends_on"], "processes." + pc.name + ".depends_on",
                         "depends on itself");
            if (!nodes.count(d))
                ctx.fail(n["depends_on"], "processes." + pc.name + ".depends_on",
                         "unknown process '" + d + "'");
        }
    }
    // Start order: dependencies first, otherwise file order (Kahn's algorithm, stable).
    std::vector<bool> placed(list.size(), false);
    while (cfg.processes.size() < list.size()) {
        bool progress = false;
        for (std::size_t i = 0; i < list.size(); ++i) {
            if (placed[i]) continue;
            const bool ready =
                std::all_of(list[i].depends_on.begin(), list[i].depends_on.end(),
                            [&](const std::string& d) { return cfg.find(d) != nullptr; });
            if (ready) {
                cfg.processes.push_back(list[i]);
                placed[i] = true;
                progress = true;
                break;  // restart the scan: keeps file order among ready processes
            }
        }
        if (!progress) {
            std::string cyc;
            for (std::size_t i = 0; i < list.size(); ++i)
                if (!placed[i]) cyc += (cyc.empty() ? "" : ", ") + list[i].name;
            std::string first;
            for (std::size_t i = 0; i < list.size(); ++i)
                if (!placed[i]) {
                    first = list[i].name;
                    break;
                }
            ctx.fail(nodes[first]["depends_on"], "processes." + first + ".depends_on",
                     "dependency cycle among: " + cyc);
        }
    }
    return cfg;
}

GroupConfig loadGroupConfig(const std::string& path,
                            const std::map<std::string, std::string>& builtin_vars,
                            const std::vector<std::string>& sets) {
    std::ifstream in(path);
    if (!in)
        throw GroupConfigError(path + ": cannot open group file (" + std::strerror(errno) + ")");
    std::stringstream ss;
    ss << in.rdbuf();
    return parseGroupConfig(ss.str(), path, builtin_vars, sets);
}

namespace {
// Resolved strings are written with "${" escaped, so the dump loads again to the same values.
std::string esc(const std::string& s) {
    std::string o;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '$' && (i + 1 < s.size() && (s[i + 1] == '{' || s[i + 1] == '$')))
            o += "$$";
        else
            o += s[i];
    }
    return o;
}
void emitMap(YAML::Emitter& e, const std::map<std::string, std::string>& m) {
    e << YAML::BeginMap;
    for (const auto& [k, v] : m) e << YAML::Key << k << YAML::Value << esc(v);
    e << YAML::EndMap;
}
}  // namespace

std::map<std::string, std::string> builtinVars(const std::string& group_file,
                                               const std::string& run_dir,
                                               const std::string& bin_dir,
                                               const std::string& source_root) {
    namespace fs = std::filesystem;
    std::string root = source_root;
    if (const char* r = std::getenv("STRIDE_ROOT"); r != nullptr && *r != '\0') root = r;
    return {{"BIN", bin_dir},
            {"ROOT", root},
            {"CONFIG_DIR", (fs::path(root) / "config").string()},
            {"GROUP_DIR", fs::absolute(group_file).parent_path().string()},
            {"RUNDIR", run_dir}};
}

std::string dumpGroupConfig(const GroupConfig& cfg) {
    YAML::Emitter e;
    e << YAML::Comment("resolved by stride-launch from " + cfg.file);
    e << YAML::BeginMap;
    e << YAML::Key << "group" << YAML::Value << cfg.group;
    e << YAML::Key << "vars" << YAML::Value;
    emitMap(e, cfg.vars);
    e << YAML::Key << "env" << YAML::Value;
    emitMap(e, cfg.env);
    e << YAML::Key << "logger" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "enabled" << YAML::Value << cfg.logger.enabled;
    e << YAML::Key << "channels" << YAML::Value << YAML::DoubleQuoted << esc(cfg.logger.channels);
    e << YAML::Key << "file" << YAML::Value << esc(cfg.logger.file);
    e << YAML::Key << "quiet_period_s" << YAML::Value << cfg.logger.quiet_period_s;
    e << YAML::Key << "stop_timeout_s" << YAML::Value << cfg.logger.stop_timeout_s;
    e << YAML::Key << "nice" << YAML::Value << cfg.logger.nice;
    e << YAML::Key << "realtime_priority" << YAML::Value << cfg.logger.realtime_priority;
    e << YAML::EndMap;
    e << YAML::Key << "processes" << YAML::Value << YAML::BeginSeq;
    for (const auto& p : cfg.processes) {
        e << YAML::BeginMap;
        e << YAML::Key << "name" << YAML::Value << p.name;
        e << YAML::Key << "exec" << YAML::Value << YAML::DoubleQuoted << esc(p.exec);
        e << YAML::Key << "respawn" << YAML::Value << p.respawn;
        e << YAML::Key << "stop_signal" << YAML::Value << signalName(p.stop_signal);
        e << YAML::Key << "stop_timeout_s" << YAML::Value << p.stop_timeout_s;
        e << YAML::Key << "depends_on" << YAML::Value << YAML::Flow << p.depends_on;
        e << YAML::Key << "start_delay_s" << YAML::Value << p.start_delay_s;
        e << YAML::Key << "env" << YAML::Value;
        emitMap(e, p.env);
        if (!p.cwd.empty()) e << YAML::Key << "cwd" << YAML::Value << esc(p.cwd);
        e << YAML::Key << "autostart" << YAML::Value << p.autostart;
        e << YAML::Key << "stop_group_on_exit" << YAML::Value << p.stop_group_on_exit;
        e << YAML::Key << "essential" << YAML::Value << p.essential;
        e << YAML::Key << "nice" << YAML::Value << p.nice;
        e << YAML::Key << "realtime_priority" << YAML::Value << p.realtime_priority;
        e << YAML::EndMap;
    }
    e << YAML::EndSeq << YAML::EndMap;
    return std::string(e.c_str()) + "\n";
}

}  // namespace stride::launcher
