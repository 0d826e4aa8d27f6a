// handover plot: pictures of a run (the paper's Figs. 4-7), of Fig. 14 and of a campaign. The
// drawing is done by the matplotlib scripts in tools/plot/; this command checks the inputs,
// picks the script and relays its verdict.
#include <filesystem>
#include <stdexcept>

#include "tools/commands.hpp"
#include "tools/plot_script.hpp"

namespace handover::cli {
namespace {

namespace fs = std::filesystem;

struct PlotOptions {
  std::vector<std::string> inputs;
  std::string output;
  std::string title;
  bool svg = false;
};

struct PlotJob {
  std::string script;               // file name in the plot script directory
  std::vector<std::string> inputs;  // the script's positional arguments
};

std::string extension(const std::string& path) { return fs::path(path).extension().string(); }

PlotJob campaign_job(const std::vector<std::string>& inputs) {
  if (inputs.size() != 2) throw std::runtime_error("plot campaign takes one directory");
  const std::string& directory = inputs[1];
  if (!fs::is_directory(directory))
    throw std::runtime_error("campaign directory '" + directory + "' does not exist");
  if (!fs::is_regular_file(fs::path(directory) / "summary.json"))
    throw std::runtime_error("campaign directory '" + directory +
                             "' has no summary.json (has the campaign finished?)");
  return {"plot_campaign.py", {directory}};
}

// What to draw follows from the inputs: `campaign DIR`, a trace CSV with an optional
// estimates CSV, or one or more fig14 JSON files.
PlotJob plan_job(const std::vector<std::string>& inputs) {
  if (inputs.front() == "campaign") return campaign_job(inputs);
  for (const std::string& input : inputs) require_input_file(input);
  const std::string kind = extension(inputs.front());
  for (const std::string& input : inputs)
    if (extension(input) != kind)
      throw std::runtime_error("cannot plot '" + input + "' together with '" + inputs.front() +
                               "': give CSV files (a trace, then its estimates) or JSON files "
                               "(fig14 results), not both");
  if (kind == ".csv") {
    if (inputs.size() > 2)
      throw std::runtime_error("plot takes a trace CSV and at most one estimates CSV, got " +
                               std::to_string(inputs.size()) + " CSV files");
    return {"plot_run.py", inputs};
  }
  if (kind == ".json") return {"plot_fig14.py", inputs};
  throw std::runtime_error("cannot tell what to plot from '" + inputs.front() +
                           "': give a trace .csv (and its estimates .csv), fig14 .json files, or "
                           "'campaign DIR'");
}

void plot(const PlotOptions& options) {
  const PlotJob job = plan_job(options.inputs);
  run_plot_script({job.script, job.inputs, {}, options.output, options.title, options.svg});
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto options = std::make_shared<PlotOptions>();
  CLI::App* command = app.add_subcommand(
      "plot",
      "Draw a run (trace CSV [estimates CSV], as the paper's Figs. 4-7), Fig. 14 (fig14 JSON "
      "files) or a campaign ('campaign DIR') as a PNG");
  command->add_option("inputs", options->inputs, "run.csv [est.csv] | fig14.json... | campaign DIR")
      ->required();
  command->add_option("-o,--output", options->output, "PNG file to write")->required();
  command->add_option("--title", options->title,
                      "Title, e.g. \"transfer, 2.05 kg\" (default: from the inputs)");
  command->add_flag("--svg", options->svg, "Also write an SVG beside the PNG");
  command->callback([options] { plot(*options); });
}

}  // namespace handover::cli
