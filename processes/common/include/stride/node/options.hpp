#pragma once
// Command line shared by every process, and loading of the process's configuration section.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "stride/common/config.hpp"
#include "stride/node/node.hpp"

namespace stride::node {

struct ProcessArgs {
    std::string config_path;                   // process configuration (sections per process)
    std::vector<std::string> config_overlays;  // FILE[:FILE...] each, merged over it in order
    std::string robot_dir;                     // config/robots/<name>/ (robot.urdf + robot.yaml)
    std::string clock = "wall";
    std::string lcm_url;
    std::string run_dir;  // where to save the resolved configuration (optional)
    bool realtime = false;
    bool no_channel_filter = false;  // NodeOptions::kernel_channel_filter off
};

// Adds the shared options to a CLI11 app.
void addProcessOptions(CLI::App& app, ProcessArgs& args);

// Loads the process configuration file with its overlays (--config-overlay, common::Config::
// loadFiles) and returns the section of process `name`. Top-level keys must name known
// processes, so a misspelt section stops start-up.
common::Config loadProcessSection(const ProcessArgs& args, const std::string& name);

// Node options from the process's config section (rate_hz) and the command line.
NodeOptions nodeOptions(const std::string& name, const ProcessArgs& args,
                        const common::Config& section);

// Writes the resolved configuration of `section` to <run_dir>/config/<name>.yaml, if run_dir set.
void saveResolvedConfig(const ProcessArgs& args, const std::string& name,
                        const common::Config& section);

// Runs main_body, turning exceptions into a message on stderr and exit code 2 (bad
// configuration / model) or 1 (anything else).
int guardedMain(const std::string& name, const std::function<int()>& main_body);

}  // namespace stride::node
