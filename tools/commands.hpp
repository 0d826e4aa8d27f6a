#pragma once
// The subcommands of the handover CLI: each adds itself to the app and runs in its callback.
#include <CLI/CLI.hpp>

namespace handover::cli {

void add_simulate_command(CLI::App& app);
void add_estimate_command(CLI::App& app);
void add_fig14_command(CLI::App& app);
void add_campaign_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_plot_frames_command(CLI::App& app);
void add_import_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);

}  // namespace handover::cli
