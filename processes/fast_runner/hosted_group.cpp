#include "hosted_group.hpp"

#include <lcm/lcm-cpp.hpp>

#include <csignal>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "event_log.hpp"

namespace stride::fast {
namespace {

struct Hosted {
    const launcher::ProcessConfig* cfg = nullptr;
    std::unique_ptr<node::Node> node;
    std::unique_ptr<node::Process> process;
};

}  // namespace

FastRunResult runHostedGroup(const launcher::GroupConfig& group, const FastRunOptions& options) {
    const auto say = [&](const std::string& line) {
        if (options.log) options.log(line);
    };
    // Everything is checked and configured before anything runs: the specs (each process's own
    // configuration checks, resolved configs written to the run folder).
    const auto specs = hostedSpecs(group);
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
    const int64_t wall0 = node::monotonicUs();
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
            node::monotonicUs() - wall0 > static_cast<int64_t>(options.max_wall_s * 1e6)) {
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
    r.wall_s = 1e-6 * static_cast<double>(node::monotonicUs() - wall0);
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
