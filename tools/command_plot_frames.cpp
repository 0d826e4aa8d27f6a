// handover plot-frames: a strip of a Bullet run's scene at chosen instants, from the frames
// file `simulate --plant bullet --frames` writes. tools/plot/plot_frames.py draws it.
#include <sstream>

#include "tools/commands.hpp"
#include "tools/plot_script.hpp"

namespace handover::cli {
namespace {

struct PlotFramesOptions {
  std::string input;
  std::string output;
  std::vector<double> times_s;
  std::string title;
  bool svg = false;
};

void plot_frames(const PlotFramesOptions& options) {
  require_input_file(options.input);
  std::vector<std::string> script_options;
  if (!options.times_s.empty()) {
    std::ostringstream times;
    times.precision(17);
    for (size_t i = 0; i < options.times_s.size(); ++i)
      times << (i ? "," : "") << options.times_s[i];
    script_options = {"--times", times.str()};
  }
  const PlotScriptRun run = {"plot_frames.py", {options.input}, script_options,
                             options.output,   options.title,   options.svg};
  run_plot_script(run);
}

}  // namespace

void add_plot_frames_command(CLI::App& app) {
  auto options = std::make_shared<PlotFramesOptions>();
  CLI::App* command = app.add_subcommand(
      "plot-frames",
      "Draw a Bullet run's scene (a frames JSON from simulate --frames) at a few instants as a "
      "PNG strip: side (x-z) and top (x-y) views of the boxes and arms");
  command->add_option("frames", options->input, "Frames JSON written by simulate --frames")
      ->required();
  command->add_option("-o,--output", options->output, "PNG file to write")->required();
  command
      ->add_option("--times", options->times_s,
                   "Instants to draw in s, e.g. 10.5,34.5 (default: the end of each hand "
                   "command's window)")
      ->delimiter(',');
  command->add_option("--title", options->title, "Title (default: the frames file's name)");
  command->add_flag("--svg", options->svg, "Also write an SVG beside the PNG");
  command->callback([options] { plot_frames(*options); });
}

}  // namespace handover::cli
