#include "tools/plot_script.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "core/shipped_config.hpp"
#include "tools/run_process.hpp"

namespace handover::cli {
namespace {

namespace fs = std::filesystem;

// $NAME if set (a test or a user pointing elsewhere), else the path baked in at configure time.
std::string configured_path(const char* name, const char* built_in) {
  const char* value = std::getenv(name);
  return value && *value ? value : built_in;
}

}  // namespace

void check_plot_output(const std::string& output) {
  if (fs::path(output).extension() != ".png")
    throw std::runtime_error("output '" + output + "' must end in .png");
  const fs::path parent = fs::path(output).parent_path();
  if (!parent.empty() && !fs::is_directory(parent))
    throw std::runtime_error("output directory '" + parent.string() + "' does not exist");
}

void require_input_file(const std::string& path) {
  if (!fs::exists(path)) throw std::runtime_error("input '" + path + "' does not exist");
  if (!fs::is_regular_file(path)) throw std::runtime_error("input '" + path + "' is not a file");
}

void run_plot_script(const PlotScriptRun& run) {
  check_plot_output(run.output);
  const std::string python = configured_path("HANDOVER_PYTHON", HANDOVER_PYTHON);
  if (::access(python.c_str(), X_OK) != 0)
    throw std::runtime_error("python3 not found at '" + python +
                             "'; plotting needs python3 with matplotlib (Debian: apt-get install "
                             "python3-matplotlib) or HANDOVER_PYTHON set to such an interpreter");
  const fs::path script =
      fs::path(shipped_data_dir("plot", "HANDOVER_PLOT_DIR", HANDOVER_PLOT_DIR)) / run.script;
  if (!fs::is_regular_file(script))
    throw std::runtime_error("plot script '" + script.string() + "' not found");

  // -B: no __pycache__ written into the source tree.
  std::vector<std::string> argv = {python, "-B", script.string(), "--output", run.output};
  if (!run.title.empty()) argv.insert(argv.end(), {"--title", run.title});
  if (run.svg) argv.push_back("--svg");
  argv.insert(argv.end(), run.options.begin(), run.options.end());
  argv.push_back("--");  // so an input named like an option stays an input
  argv.insert(argv.end(), run.inputs.begin(), run.inputs.end());

  const ProcessResult result = run_process(argv);
  std::string message = result.error_output;
  while (!message.empty() && message.back() == '\n') message.pop_back();
  // A crash of the interpreter is named as such, so it is not mistaken for one of handover's.
  if (result.signal != 0)
    throw std::runtime_error(python + " running " + run.script + " was killed by signal " +
                             std::to_string(result.signal) + " (" + ::strsignal(result.signal) +
                             ")" + (message.empty() ? "" : ": " + message));
  if (result.exit_code != 0)
    throw std::runtime_error(message.empty() ? run.script + " failed with exit code " +
                                                   std::to_string(result.exit_code)
                                             : message);
  if (!message.empty()) std::cerr << message << '\n';  // warnings of a successful run
  std::cout << "Plot written to " << run.output;
  if (run.svg) std::cout << " and " << fs::path(run.output).replace_extension(".svg").string();
  std::cout << ".\n";
}

}  // namespace handover::cli
