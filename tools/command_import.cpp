// handover import: a recording (libbarrett's exportCSV or any CSV) turned into a standard trace
// through a column-mapping YAML (docs/hardware.md).
#include <iostream>

#include "core/atomic_file.hpp"
#include "core/task.hpp"
#include "plants/replay/trace_import.hpp"
#include "tools/commands.hpp"
#include "tools/version.hpp"

namespace handover::cli {
namespace {

struct ImportOptions {
  std::string source;
  std::string mapping;
  std::string task;
  std::string scenario = "transfer";
  std::string output;
};

}  // namespace

void add_import_command(CLI::App& app) {
  auto options = std::make_shared<ImportOptions>();
  CLI::App* command = app.add_subcommand(
      "import",
      "Convert a recording (e.g. libbarrett's exportCSV) into a trace through a column mapping");
  command->add_option("source", options->source, "Recorded CSV (with or without a header)")
      ->required();
  command->add_option("--mapping", options->mapping, "Column-mapping YAML (configs/import/)")
      ->required();
  command->add_option(
      "--task", options->task,
      "Task file the run executed: set points and hand commands the recording lacks");
  command->add_option("--scenario", options->scenario, "Scenario of the task file")
      ->capture_default_str();
  command->add_option("-o,--output", options->output, "Trace CSV to write")->required();
  command->callback([options] {
    const ImportMapping mapping = ImportMapping::load(options->mapping);
    std::optional<Task> task;
    if (!options->task.empty()) task = TaskConfig::load(options->task).task(options->scenario);
    check_writable(options->output);
    Trace trace = import_trace(mapping, options->source, task ? &task->plan : nullptr);
    // What the trace was made from (docs/traces.md); a recording has no plant, seed or mass.
    trace.set_metadata("made_by", "handover import");
    trace.set_metadata("tool_version", tool_version());
    trace.set_metadata("plant", "recording");
    trace.set_metadata("source", options->source);
    trace.set_metadata("source_hash", file_content_hash(options->source));
    trace.set_metadata("mapping", options->mapping);
    trace.set_metadata("mapping_hash", file_content_hash(options->mapping));
    if (task) {
      trace.set_metadata("scenario", options->scenario);
      trace.set_metadata("task", options->task);
      trace.set_metadata("task_hash", file_content_hash(options->task));
    }
    write_trace(trace, options->output);
    std::cout << "Imported " << trace.samples.size() << " samples over "
              << trace.samples.back().time_s - trace.samples.front().time_s << " s from "
              << options->source
              << (mapping.joint_angles ? " (endpoint by forward kinematics)" : "")
              << (task ? "; set points and commands from " + options->task + " (" +
                             options->scenario + ")"
                       : std::string())
              << ". Trace written to " << options->output << ".\n";
  });
}

}  // namespace handover::cli
