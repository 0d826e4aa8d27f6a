#pragma once
// Runs one of the matplotlib scripts in tools/plot/ as a child process (no shell) and relays
// its verdict: what `handover plot` and `handover compare --plot` share.
#include <string>
#include <vector>

namespace handover::cli {

struct PlotScriptRun {
  std::string script;                // file name in the plot script directory
  std::vector<std::string> inputs;   // the script's positional arguments
  std::vector<std::string> options;  // further script options, e.g. {"--lag", "0.2"}
  std::string output;                // the PNG
  std::string title;                 // empty: the script's default
  bool svg = false;                  // also an SVG beside the PNG
};

// Throws std::runtime_error unless `output` ends in .png and its directory exists: checked
// before any work, so a bad name costs nothing.
void check_plot_output(const std::string& output);

// Throws std::runtime_error unless `path` is an existing regular file.
void require_input_file(const std::string& path);

// Runs the script with $HANDOVER_PYTHON (default: the configured python3) from
// $HANDOVER_PLOT_DIR (default: share/handover/plot when installed, else the source tree's
// tools/plot). Throws std::runtime_error with the script's message when it fails; prints
// "Plot written to ..." when it succeeds.
void run_plot_script(const PlotScriptRun& run);

}  // namespace handover::cli
