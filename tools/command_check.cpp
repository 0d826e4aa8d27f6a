// handover check: a property suite evaluated on one run (a trace and, optionally, the
// estimates computed from it). Exit status: 0 when every applicable property holds, 2 when one
// fails, 1 on an error; a property that is not applicable neither passes nor fails.
#include <iostream>
#include <memory>
#include <string>

#include "core/atomic_file.hpp"
#include "properties/estimate_signals.hpp"
#include "properties/property_suite.hpp"
#include "tools/commands.hpp"

namespace handover::cli {
namespace {

struct CheckOptions {
  std::string suite;
  std::string trace;
  std::string estimates;
  std::string json;
};

// CLI11 returns a RuntimeError's code from main without printing anything.
constexpr int kPropertyFailedExitCode = 2;

}  // namespace

void add_check_command(CLI::App& app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* command = app.add_subcommand(
      "check",
      "Check a property suite on a run; exit 0 if all applicable properties hold, 2 if "
      "one fails, 1 on errors");
  command->add_option("suite", options->suite, "Property suite YAML (e.g. configs/suites/)")
      ->required();
  command->add_option("trace", options->trace, "Trace CSV (the simulate output or a recording)")
      ->required();
  command->add_option("estimates", options->estimates,
                      "Estimates CSV from `handover estimate` on this trace");
  command->add_option("--json", options->json, "Also write the results as JSON here");
  command->callback([options] {
    if (!options->json.empty()) check_writable(options->json);
    const PropertySuite suite = PropertySuite::load_file(options->suite);
    // An est.csv given on the command line replaces estimates the trace recorded online.
    const Trace trace = read_trace(options->trace);
    const bool given = !options->estimates.empty();
    SignalTable table = make_run_signal_table(trace, !given);
    std::string estimates_from;
    if (given) {
      add_estimate_signals(options->estimates, &table);
      estimates_from = "the est.csv given";
    } else if (trace.extra_column("map_mode_index") >= 0) {
      estimates_from = "the trace's online estimate";
    }
    const SuiteSummary summary = check_suite(suite, table, estimates_from);
    std::cout << summary.BriefReport();
    if (!options->json.empty()) {
      AtomicFile file(options->json);
      file.stream() << to_json(summary).dump(2) << '\n';
      file.commit();
    }
    if (summary.any_failed()) throw CLI::RuntimeError(kPropertyFailedExitCode);
  });
}

}  // namespace handover::cli
