// handover: property suites, fault campaigns and estimator runs on simulated and recorded
// hand-over traces. Each subcommand lives in its own file; this one only dispatches and turns
// errors into one clear message and a non-zero exit.
#include <CLI/CLI.hpp>
#include <iostream>

#include "tools/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "handover: test grasp-state estimators and controllers of a two-arm hand-over "
      "against physics"};
  app.require_subcommand(1);
  handover::cli::add_simulate_command(app);
  handover::cli::add_estimate_command(app);
  handover::cli::add_fig14_command(app);
  handover::cli::add_campaign_command(app);
  handover::cli::add_check_command(app);
  handover::cli::add_plot_command(app);
  handover::cli::add_plot_frames_command(app);
  handover::cli::add_import_command(app);
  handover::cli::add_compare_command(app);
  handover::cli::add_calibrate_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "handover: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
