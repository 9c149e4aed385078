#include "hosted_group.hpp"

#include <time.h>
#include <lcm/lcm-cpp.hpp>

#include <csignal>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "scenario.hpp"
#include "servo_driver.hpp"
#include "sim_process.hpp"
#include "state_estimator.hpp"
#include "step_planner.hpp"
#include "walking_control.hpp"

namespace stride::fast {
namespace {

int64_t monoUs() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

std::string basename(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

// The group's lcm-logger in process: every message of `channels`, in handling order, with its
// publish time as the event's time stamp, through LCM's event-log writer.
class EventLog {
  public:
    EventLog(lcm::LCM& lcm, const std::string& path, const std::string& channels)
        : lcm_(lcm), file_(path, "w") {
        if (!file_.good()) throw std::runtime_error("cannot write the log " + path);
        sub_ = lcm_.subscribeFunction(channels, &EventLog::onMessage, this);
        sub_->setQueueCapacity(0);
    }
    ~EventLog() { lcm_.unsubscribe(sub_); }
    EventLog(const EventLog&) = delete;
    EventLog& operator=(const EventLog&) = delete;
    int64_t events() const { return events_; }
    int64_t failed() const { return failed_; }

  private:
    static void onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel,
                          EventLog* self) {
        lcm::LogEvent e{};
        e.eventnum = self->events_;
        e.timestamp = rbuf->recv_utime;
        e.channel = channel;
        e.datalen = static_cast<int32_t>(rbuf->data_size);
        e.data = rbuf->data;
        if (self->file_.writeEvent(&e) == 0) {
            ++self->events_;
        } else {
            ++self->failed_;
        }
    }
    lcm::LCM& lcm_;
    lcm::LogFile file_;
    lcm::Subscription* sub_ = nullptr;
    int64_t events_ = 0;
    int64_t failed_ = 0;
};

struct Hosted {
    const launcher::ProcessConfig* cfg = nullptr;
    std::unique_ptr<node::Node> node;
    std::unique_ptr<node::Process> process;
};

}  // namespace

std::vector<std::string> splitCommandLine(const std::string& line) {
    std::vector<std::string> words;
    std::string w;
    bool in_word = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (c == ' ' || c == '\t' || c == '\n') {
            if (in_word) words.push_back(w);
            w.clear();
            in_word = false;
        } else if (c == '\'' || c == '"') {
            const std::size_t end = line.find(c, i + 1);
            if (end == std::string::npos) throw std::invalid_argument("unclosed quote in: " + line);
            const std::string quoted = line.substr(i + 1, end - i - 1);
            if (c == '"' && quoted.find_first_of("$`\\") != std::string::npos)
                throw std::invalid_argument("shell expansion inside \"...\" in: " + line);
            w += quoted;
            in_word = true;
            i = end;
        } else if (c == '\\') {
            if (i + 1 >= line.size()) throw std::invalid_argument("trailing backslash in: " + line);
            w += line[++i];
            in_word = true;
        } else if (std::string("|;&<>`$(){}*?~#").find(c) != std::string::npos) {
            throw std::invalid_argument(
                std::string("'") + c +
                "' needs a shell, which the fast runner does not use: " + line);
        } else {
            w += c;
            in_word = true;
        }
    }
    if (in_word) words.push_back(w);
    return words;
}

const std::vector<Hostable>& hostablePrograms() {
    using node::ProcessArgs;
    using node::specFromCommandLine;
    static const std::vector<Hostable> table = {
        {"stride-sim",
         [](const std::vector<std::string>& argv) {
             processes::SimCommandLine cl;
             return specFromCommandLine(
                 "Stride Bullet simulator", argv,
                 [&](const ProcessArgs& a) { return processes::simSpec(a, cl); },
                 [&](CLI::App& app) { processes::addSimOptions(app, cl); });
         }},
        {"stride-servo-driver",
         [](const std::vector<std::string>& argv) {
             return specFromCommandLine("Stride servo driver", argv, processes::servoDriverSpec);
         }},
        {"stride-state-estimator",
         [](const std::vector<std::string>& argv) {
             return specFromCommandLine("Stride state estimator", argv,
                                        processes::stateEstimatorSpec);
         }},
        {"stride-step-planner",
         [](const std::vector<std::string>& argv) {
             return specFromCommandLine("Stride step planner", argv, processes::stepPlannerSpec);
         }},
        {"stride-walking-control",
         [](const std::vector<std::string>& argv) {
             return specFromCommandLine("Stride walking control", argv,
                                        walking_control::walkingControlSpec);
         }},
        {"stride-scenario",
         [](const std::vector<std::string>& argv) {
             processes::ScenarioCommandLine cl;
             return specFromCommandLine(
                 "Stride scenario player", argv,
                 [&](const ProcessArgs& a) { return processes::scenarioSpec(a, cl); },
                 [&](CLI::App& app) { processes::addScenarioOptions(app, cl); });
         }},
    };
    return table;
}

FastRunResult runHostedGroup(const launcher::GroupConfig& group, const FastRunOptions& options) {
    const auto say = [&](const std::string& line) {
        if (options.log) options.log(line);
    };
    // Everything is checked and configured before anything runs: the specs (each process's own
    // configuration checks, resolved configs written to the run folder).
    std::vector<std::pair<const launcher::ProcessConfig*, node::ProcessSpec>> specs;
    for (const auto& pc : group.processes) {
        if (!pc.autostart) continue;
        std::vector<std::string> argv;
        try {
            argv = splitCommandLine(pc.exec);
        } catch (const std::invalid_argument& e) {
            throw std::runtime_error("[" + pc.name + "] exec: " + e.what());
        }
        if (argv.empty()) throw std::runtime_error("[" + pc.name + "] exec is empty");
        const std::string program = basename(argv[0]);
        const Hostable* h = nullptr;
        for (const auto& entry : hostablePrograms())
            if (entry.program == program) h = &entry;
        if (h == nullptr) {
            std::string known;
            for (const auto& entry : hostablePrograms()) known += " " + entry.program;
            throw std::runtime_error("[" + pc.name + "] program '" + program +
                                     "' cannot be hosted (hostable:" + known + ")");
        }
        node::ProcessSpec spec;
        try {
            spec = h->spec(argv);
        } catch (const node::CommandLineExit& e) {
            throw std::runtime_error("[" + pc.name + "] bad command line (exit " +
                                     std::to_string(e.code) + "): " + pc.exec);
        }
        if (spec.options.clock != node::ClockMode::Sim)
            throw std::runtime_error("[" + pc.name +
                                     "] runs on the wall clock: the fast runner hosts lockstep "
                                     "groups only (--clock sim)");
        specs.emplace_back(&pc, std::move(spec));
    }

    lcm::LCM lcm("memq://");
    if (!lcm.good()) throw std::runtime_error("cannot open LCM's in-process provider memq://");
    std::unique_ptr<EventLog> event_log;
    if (group.logger.enabled) {
        // First subscriber: every message is logged before any process handles it.
        event_log = std::make_unique<EventLog>(
            lcm, (std::filesystem::path(options.run_dir) / group.logger.file).string(),
            group.logger.channels);
    }
    std::vector<Hosted> hosted;
    node::ClockMaster* master = nullptr;
    node::Node* master_node = nullptr;
    std::string master_name;
    for (auto& [pc, spec] : specs) {
        Hosted h;
        h.cfg = pc;
        h.node = std::make_unique<node::Node>(spec.options, lcm);
        h.process = spec.make(*h.node);
        if (node::ClockMaster* m = h.process->clockMaster()) {
            if (master != nullptr)
                throw std::runtime_error("[" + pc->name + "] a second lockstep clock master");
            master = m;
            master_node = h.node.get();
            master_name = pc->name;
        }
        say("[" + pc->name + "] hosted (" + spec.options.name + ", " +
            std::to_string(static_cast<int>(spec.options.rate_hz)) + " Hz)");
        hosted.push_back(std::move(h));
    }
    if (master == nullptr)
        throw std::runtime_error("no lockstep clock master (stride-sim) in the group");
    // Hosting starts with a hello (SIM_SYNC); memq:// drops a message nobody subscribes to, so
    // only once every process, the simulator's barrier included, has made its subscriptions.
    for (auto& h : hosted) {
        if (h.node.get() == master_node) continue;
        node::Process* p = h.process.get();
        h.node->host([p](int64_t now_us) { p->tick(now_us); });
    }

    FastRunResult r;
    master->waitForParticipants();
    const int64_t wall0 = monoUs();
    const auto finished = [&]() -> bool {
        for (const auto& h : hosted) {
            if (!h.node->failure().empty()) {
                r.exit_code = 1;
                r.reason = "[" + h.cfg->name + "] FAILED: " + h.node->failure() +
                           " (a hosted process is not respawned)";
                return true;
            }
            if (h.node.get() != master_node && h.node->stopRequested()) {
                // As stop_group_on_exit: its end is the run's end; any other stop is a failure.
                r.exit_code = h.cfg->stop_group_on_exit || h.cfg->essential ? 0 : 1;
                r.reason = "[" + h.cfg->name + "] stopped";
                return true;
            }
        }
        if (options.max_wall_s > 0.0 &&
            monoUs() - wall0 > static_cast<int64_t>(options.max_wall_s * 1e6)) {
            r.reason = "wall-time limit reached";
            return true;
        }
        return false;
    };
    for (;;) {
        if (master_node->stopRequested()) {
            r.reason = "stop requested (signal)";
            break;
        }
        if (!master->step()) {
            r.reason = "[" + master_name + "] reached its --max-time";
            break;
        }
        ++r.steps;
        if (finished()) break;
    }
    master_node->drain();  // the last step's answers reach the log
    r.wall_s = 1e-6 * static_cast<double>(monoUs() - wall0);
    r.sim_s = 1e-6 * static_cast<double>(master_node->nowUs());
    if (event_log) {
        r.messages = event_log->events();
        if (event_log->failed() > 0) {
            r.exit_code = r.exit_code == 0 ? 1 : r.exit_code;
            r.reason += "; " + std::to_string(event_log->failed()) + " log writes failed";
        }
    }
    // Processes go before the LCM they are subscribed on (members are destroyed in reverse).
    hosted.clear();
    event_log.reset();
    return r;
}

}  // namespace stride::fast
