#pragma once
// The subcommands of the handover CLI: each adds itself to the app and runs in its callback.
#include <CLI/CLI.hpp>

namespace handover::cli {

// A number in [low, high]: text that is no number (`2,05`) is called that, not "out of range".
inline CLI::Validator number_in(double low, double high) {
  const CLI::Validator range = CLI::Range(low, high);
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value))
          return "'" + text + "' is not a number" +
                 (text.find(',') != std::string::npos ? " (write a decimal point: 2.05)" : "");
        return range(text);
      },
      range.get_description());
}

void add_simulate_command(CLI::App& app);
void add_estimate_command(CLI::App& app);
void add_fig14_command(CLI::App& app);
void add_campaign_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_plot_frames_command(CLI::App& app);
void add_import_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_diff_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_config_reference_command(CLI::App& app);

}  // namespace handover::cli
