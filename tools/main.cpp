// handover: property suites, fault campaigns and estimator runs on simulated and recorded
// hand-over traces. Each subcommand lives in its own file; this one only dispatches and turns
// errors into one clear message and a non-zero exit (the codes: docs/bad_inputs.md).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <iostream>
#include <string>
#include <vector>

#include "core/edit_distance.hpp"
#include "tools/commands.hpp"
#include "tools/version.hpp"

namespace {

using handover::nearest;

std::vector<std::string> subcommand_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(command->get_name());
  return names;
}

// "--mas" → "--mass": the long and short names of a subcommand's options.
std::vector<std::string> flag_names(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
    for (const std::string& name : option->get_snames()) names.push_back("-" + name);
  }
  return names;
}

// After a parse error: a "did you mean" for each unexpected flag of the subcommand in use.
void suggest_flags(const CLI::App& app, const std::vector<std::string>& arguments,
                   const std::string& error) {
  const std::vector<CLI::App*> used = app.get_subcommands();
  if (used.empty()) return;
  const std::vector<std::string> known = flag_names(*used.front());
  for (const std::string& argument : arguments) {
    if (!argument.starts_with("-") || argument.size() < 2 || argument == "--") continue;
    if (std::isdigit(static_cast<unsigned char>(argument[1])) || argument[1] == '.') continue;
    const std::string name = argument.substr(0, argument.find('='));
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    if (error.find(name) == std::string::npos) continue;  // not what the parser refused
    const std::string suggestion = nearest(name, known);
    if (!suggestion.empty())
      std::cerr << "handover " << used.front()->get_name() << ": unknown option '" << name
                << "'; did you mean '" << suggestion << "'?\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "handover: test grasp-state estimators and controllers of a two-arm hand-over "
      "against physics"};
  app.require_subcommand(1);
  app.set_version_flag("--version", handover::cli::tool_version());
  handover::cli::add_simulate_command(app);
  handover::cli::add_estimate_command(app);
  handover::cli::add_fig14_command(app);
  handover::cli::add_campaign_command(app);
  handover::cli::add_check_command(app);
  handover::cli::add_plot_command(app);
  handover::cli::add_plot_frames_command(app);
  handover::cli::add_import_command(app);
  handover::cli::add_compare_command(app);
  handover::cli::add_diff_command(app);
  handover::cli::add_report_command(app);
  handover::cli::add_calibrate_command(app);
  handover::cli::add_config_reference_command(app);
  const std::vector<std::string> arguments(argv + 1, argv + argc);
  // An unknown subcommand would read as "A subcommand is required": name it and suggest one.
  if (!arguments.empty() && !arguments.front().starts_with("-")) {
    const std::vector<std::string> names = subcommand_names(app);
    if (std::find(names.begin(), names.end(), arguments.front()) == names.end()) {
      const std::string suggestion = nearest(arguments.front(), names);
      std::cerr << "handover: error: unknown subcommand '" << arguments.front() << "'"
                << (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?")
                << " (handover --help lists them)\n";
      return static_cast<int>(CLI::ExitCodes::ExtrasError);
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    if (code != 0) suggest_flags(app, arguments, e.what());
    return code;
  } catch (const std::exception& e) {
    std::cerr << "handover: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
