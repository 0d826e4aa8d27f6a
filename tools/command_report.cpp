// handover report: a finished campaign's output directory as one self-contained HTML page
// (properties/campaign_report_html.hpp), written atomically; a whole `handover campaign` also
// writes it beside summary.json. Exit status 1 when the directory is no finished campaign's
// output or one of its files is malformed, with nothing written.
#include <iostream>
#include <memory>
#include <string>

#include "properties/campaign_report_html.hpp"
#include "tools/commands.hpp"

namespace handover::cli {
namespace {

struct ReportOptions {
  std::string directory;
  std::string output;  // default: <directory>/report.html
};

void run_report(const ReportOptions& o) {
  const std::string output = o.output.empty() ? o.directory + "/report.html" : o.output;
  const WrittenReport report = write_campaign_report(o.directory, output);
  std::cout << "Report of " << o.directory << " written to " << report.path << " ("
            << (report.bytes + 512) / 1024 << " KB): " << report.properties << " properties, "
            << report.requirements << " requirements, " << report.failing_trials
            << " failing trials.\n";
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* command = app.add_subcommand(
      "report", "Write a finished campaign's output as one self-contained HTML page (report.html)");
  command->add_option("OUT_DIR", options->directory, "The campaign's output directory")->required();
  command->add_option("-o,--output", options->output,
                      "The HTML file to write (default: OUT_DIR/report.html)");
  command->callback([options] { run_report(*options); });
}

}  // namespace handover::cli
