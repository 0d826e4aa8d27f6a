#include "properties/campaign_report_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "campaign/html.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace handover {
namespace {

namespace fs = std::filesystem;

std::string general(double value) {
  if (!std::isfinite(value)) return fixed(value, 0);
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string two_digits(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", value);
  return text;
}

std::string link(const std::string& base, const std::string& file) {
  return url_path(base == "." ? file : base + "/" + file);
}

// A Fig. 14 campaign's requirements (on the MAP error's means) are in fig14.json, a hand-over
// campaign's in summary.json.
bool fig14_requirements(const CampaignOutput& o) {
  return o.fig14.present() && o.fig14.value.contains("requirements");
}

std::string header_html(const CampaignOutput& o) {
  const nlohmann::json& s = o.summary.value;
  const nlohmann::json& judged = fig14_requirements(o) ? o.fig14.value : s;
  std::string line = std::to_string(s.value("trials", uint64_t{0})) + " trials";
  if (o.has_failure_list) line += ", " + std::to_string(o.failing_trials) + " failing";
  if (judged.contains("requirements") && judged["requirements"].is_array()) {
    std::map<std::string, int> counts;
    for (const nlohmann::json& r : judged["requirements"])
      if (r.is_object() && r.contains("verdict") && r["verdict"].is_string())
        ++counts[r["verdict"]];
    line += "; requirements: " + std::to_string(counts["met"]) + " met, " +
            std::to_string(counts["violated"]) + " violated, " +
            std::to_string(counts["undecided"]) + " undecided";
  }
  std::string nav;
  auto item = [&](bool shown, const char* id, const char* label) {
    if (shown)
      nav += std::string(nav.empty() ? "" : " · ") + "<a href=\"#" + id + "\">" + label + "</a>";
  };
  item(judged.contains("requirements"), "requirements", "requirements");
  item(true, "properties", "properties");
  item(o.fig14.present(), "fig14", "Fig. 14");
  item(!o.map_errors.empty(), "map-error", "MAP error");
  item(o.counterexample.present(), "counterexample", "counterexample");
  item(o.has_failure_list, "failures", "failing trials");
  item(!o.parameters.empty() || !o.campaign_text.empty(), "parameters", "parameters");
  item(o.coverage.present(), "coverage", "coverage");
  item(true, "overview", "campaign");
  return "<h1>Campaign '" + escape_html(o.name) + "'</h1>\n<p id=\"headline\">" +
         escape_html(line) + "</p>\n<nav>" + nav + "</nav>\n";
}

std::string fig14_html(const CampaignOutput& o) {
  const ReportJson& f = o.fig14;
  const nlohmann::json& cells = report_field(f, f.value, "cells", "cells");
  if (!cells.is_array()) throw InputError(f.path, 0, "cells", "expected a list");
  std::vector<std::string> scenarios;
  std::vector<double> masses;
  std::map<std::pair<std::string, double>, std::string> text;
  for (size_t i = 0; i < cells.size(); ++i) {
    const std::string field = "cells[" + std::to_string(i) + "]";
    const std::string scenario = report_string(f, cells[i], "scenario", field + ".scenario");
    const double mass = report_number(f, cells[i], "mass_kg", field + ".mass_kg");
    const double mean =
        report_number(f, cells[i], "mean_error_percent", field + ".mean_error_percent");
    const nlohmann::json& interval = report_field(f, cells[i], "interval", field + ".interval");
    if (!interval.is_array() || interval.size() != 2 || !interval[0].is_number() ||
        !interval[1].is_number())
      throw InputError(f.path, 0, field + ".interval", "expected [lower, upper]");
    const double delay =
        report_number(f, cells[i], "mean_detection_delay_s", field + ".mean_detection_delay_s");
    const double undetected =
        report_number(f, cells[i], "undetected_transitions", field + ".undetected_transitions");
    if (std::find(scenarios.begin(), scenarios.end(), scenario) == scenarios.end())
      scenarios.push_back(scenario);
    if (std::find(masses.begin(), masses.end(), mass) == masses.end()) masses.push_back(mass);
    text[{scenario, mass}] =
        "<td data-cell=\"" + escape_html(scenario) + "/" + fixed(mass, 3) + "\" class=\"num\">" +
        fixed(mean, 2) + " % [" + fixed(interval[0].get<double>(), 2) + ", " +
        fixed(interval[1].get<double>(), 2) + "]<br><span class=\"note\">" + "delay " +
        fixed(delay, 2) + " s, " + general(undetected) + " undetected</span></td>";
  }
  std::string html =
      "<section id=\"fig14\">\n<h2>Fig. 14: MAP mode wrong (% of steps)</h2>\n<p>Per scenario "
      "and object mass: the mean over trials with its " +
      fixed(100.0 * f.value.value("confidence", 0.95), 0) +
      " % Student-t interval of the mean, the mean detection delay and the transitions never "
      "detected (" +
      std::to_string(f.value.value("trials_per_cell", 0)) + " trials per cell, estimator " +
      escape_html(f.value.value("estimator", std::string("?"))) +
      ").</p>\n<table>\n<thead><tr><th>scenario</th>";
  for (const double mass : masses) html += "<th>" + fixed(mass, 3) + " kg</th>";
  html += "</tr></thead>\n<tbody>\n";
  for (const std::string& scenario : scenarios) {
    html += "<tr data-scenario=\"" + escape_html(scenario) + "\"><th scope=\"row\">" +
            escape_html(scenario) + "</th>";
    for (const double mass : masses) {
      const auto cell = text.find({scenario, mass});
      html += cell == text.end() ? "<td></td>" : cell->second;
    }
    html += "</tr>\n";
  }
  return html + "</tbody></table>\n</section>\n";
}

std::string map_error_html(const CampaignOutput& o) {
  std::string html =
      "<section id=\"map-error\">\n<h2>MAP mode wrong (% of steps, Fig. 14's quantity)</h2>\n"
      "<p>Per scenario: the mean over trials, with the Student-t interval of the mean cut to "
      "[0, 100] %.</p>\n<table>\n<thead><tr><th>scenario</th><th>mean</th><th>interval</th>"
      "<th>trials</th></tr></thead>\n<tbody>\n";
  for (const ScenarioMapError& e : o.map_errors)
    html +=
        "<tr data-scenario=\"" + escape_html(e.scenario) + "\"><td>" + escape_html(e.scenario) +
        "</td><td class=\"num\">" + fixed(e.interval ? e.interval->mean : e.mean, 2) +
        " %</td><td class=\"num\">" +
        (e.interval ? "[" + fixed(e.interval->lower, 2) + ", " + fixed(e.interval->upper, 2) + "]"
                    : std::string("(one trial)")) +
        "</td><td class=\"num\">" + std::to_string(e.trials) + "</td></tr>\n";
  return html + "</tbody></table>\n</section>\n";
}

std::string counterexample_html(const CampaignOutput& o, const std::string& base) {
  const ReportJson& c = o.counterexample;
  const nlohmann::json& v = c.value;
  const double trial = report_number(c, v, "trial", "trial");
  const std::string index = general(trial);
  const std::string property = report_string(c, v, "property", "property");
  const nlohmann::json& original = report_field(c, v, "original_parameters", "original_parameters");
  const nlohmann::json& minimal = report_field(c, v, "minimal_parameters", "minimal_parameters");
  const nlohmann::json& robustness =
      report_field(c, v, "robustness_at_start", "robustness_at_start");
  std::string html =
      "<section id=\"counterexample\">\n<h2>Worst counterexample</h2>\n<p>Trial <strong "
      "id=\"counterexample-trial\">" +
      index + "</strong> (" + escape_html(report_string(c, v, "scenario", "scenario")) +
      ") fails <code id=\"counterexample-property\">" + escape_html(property) + "</code>" +
      (robustness.is_number() ? " with robustness " + general(robustness.get<double>())
                              : std::string(" (a mode property: robustness −∞)")) +
      "; its parameters, shrunk toward the nominal case while it still fails, in " +
      general(report_number(c, v, "shrink_evaluations", "shrink_evaluations")) + " runs";
  const std::string trace = "failures/trial_" + index + ".csv";
  if (fs::exists(fs::path(o.directory) / trace))
    html += " (<a href=\"" + escape_html(link(base, trace)) + "\">its trace as drawn</a>)";
  html +=
      ":</p>\n<table>\n<thead><tr><th>parameter</th><th>drawn</th><th>shrunk</th></tr></thead>\n"
      "<tbody>\n";
  if (!original.is_object() || !minimal.is_object())
    throw InputError(c.path, 0, "original_parameters", "expected a mapping of parameters");
  for (const auto& [name, drawn] : original.items()) {
    const std::string field = "original_parameters." + name;
    const double a = report_number(c, original, name, field);
    const bool has_shrunk = minimal.contains(name);
    const double b = has_shrunk ? report_number(c, minimal, name, "minimal_parameters." + name) : a;
    html += "<tr data-parameter=\"" + escape_html(name) + "\"><td><code>" + escape_html(name) +
            "</code></td><td class=\"num\">" + general(a) + "</td><td class=\"num" +
            (a != b ? " changed" : "") + "\">" + general(b) + "</td></tr>\n";
  }
  return html + "</tbody></table>\n<p>Reproduce it:</p>\n<pre id=\"reproduce\"><code>" +
         escape_html(report_string(c, v, "reproduce", "reproduce")) + "</code></pre>\n</section>\n";
}

std::string failures_html(const CampaignOutput& o, const std::string& base) {
  std::string html =
      "<section id=\"failures\">\n<h2>Failing trials</h2>\n<p id=\"failure-count\">" +
      std::to_string(o.failing_trials) + " trials failed at least one requirement (" +
      "<a href=\"" + escape_html(link(base, "failures.tsv")) +
      "\">failures.tsv</a> lists them all); the traces of " + std::to_string(o.kept_traces) +
      " are kept in <a href=\"" + escape_html(link(base, "failures/")) + "\">failures/</a>.";
  if (o.failures.size() < o.failing_trials)
    html += " Shown: the " + std::to_string(o.failures.size()) +
            " with a kept trace or among the first " +
            std::to_string(CampaignOutput::kShownFailures) + ".";
  if (!o.campaign_file.empty())
    html += " Rerun one with <code>handover campaign " + escape_html(o.campaign_file) +
            " --trial &lt;trial&gt; --trace t.csv</code>.";
  html +=
      "</p>\n<table>\n<thead><tr><th>trial</th><th>scenario</th><th>failed</th><th>trace</th>"
      "</tr></thead>\n<tbody>\n";
  for (const ReportedFailure& f : o.failures) {
    const std::string index = std::to_string(f.trial);
    std::string failed;
    for (size_t start = 0; start <= f.failed.size();) {
      const size_t comma = std::min(f.failed.find(',', start), f.failed.size());
      failed += (failed.empty() ? "" : ", ") + std::string("<code>") +
                escape_html(f.failed.substr(start, comma - start)) + "</code>";
      start = comma + 1;
    }
    html +=
        "<tr data-trial=\"" + index + "\"><td class=\"num\">" + index + "</td><td>" +
        escape_html(f.scenario) + "</td><td>" + failed + "</td><td>" +
        (f.has_trace ? "<a href=\"" + escape_html(link(base, "failures/trial_" + index + ".csv")) +
                           "\">trial_" + index + ".csv</a>"
                     : std::string()) +
        "</td></tr>\n";
  }
  return html + "</tbody></table>\n</section>\n";
}

std::string parameters_html(const CampaignOutput& o) {
  std::string html =
      "<section id=\"parameters\">\n<h2>Trial parameters</h2>\n<p>Each parameter's "
      "distribution as the campaign file gives it, and the values the trials drew (over the "
      "trials the estimates use).</p>\n<table>\n<thead><tr><th>parameter</th><th>distribution"
      "</th><th>trials</th><th>min</th><th>mean</th><th>max</th><th>drawn</th></tr></thead>\n"
      "<tbody>\n";
  for (const DrawnParameter& p : o.parameters) {
    std::vector<uint64_t> counts;
    std::vector<std::string> titles;
    if (!p.values.empty()) {
      for (const auto& [value, count] : p.values) {
        counts.push_back(count);
        titles.push_back(general(value) + ": " + std::to_string(count) + " trials");
      }
    } else {
      const double width = (p.max - p.min) / static_cast<double>(p.bins.size());
      for (size_t i = 0; i < p.bins.size(); ++i) {
        counts.push_back(p.bins[i]);
        titles.push_back("[" + general(p.min + width * static_cast<double>(i)) + ", " +
                         general(p.min + width * static_cast<double>(i + 1)) +
                         "): " + std::to_string(p.bins[i]) + " trials");
      }
    }
    std::string values;
    if (!p.values.empty() && p.values.size() <= 4)
      for (const auto& [value, count] : p.values)
        values += " <span class=\"note\">" + general(value) + " &times;" + std::to_string(count) +
                  "</span>";
    html += "<tr data-parameter=\"" + escape_html(p.name) + "\"><td><code>" + escape_html(p.name) +
            "</code></td><td><code>" + escape_html(p.distribution) +
            "</code></td><td class=\"num\">" + std::to_string(p.trials) +
            "</td><td class=\"num\">" + general(p.min) + "</td><td class=\"num\">" +
            general(p.mean) + "</td><td class=\"num\">" + general(p.max) + "</td><td>" +
            bars_svg(counts, titles) + values + "</td></tr>\n";
  }
  html += "</tbody></table>\n";
  if (!o.campaign_text.empty())
    html += "<details id=\"campaign-text\"><summary>The campaign file" +
            (o.campaign_file.empty() ? std::string() : " (" + escape_html(o.campaign_file) + ")") +
            "</summary>\n<pre>" + escape_html(o.campaign_text) + "</pre></details>\n";
  return html + "</section>\n";
}

std::string coverage_count(const ReportJson& c, const nlohmann::json& count,
                           const std::string& field) {
  const double seen = report_number(c, count, "occurrences", field + ".occurrences");
  const double caught = report_number(c, count, "caught", field + ".caught");
  return general(seen) + " (" + (seen > 0 ? fixed(100.0 * caught / seen, 0) : "-") + " %)";
}

std::string coverage_html(const CampaignOutput& o) {
  const ReportJson& c = o.coverage;
  const nlohmann::json& v = c.value;
  const nlohmann::json& kinds = report_field(c, v, "fault_kinds", "fault_kinds");
  const nlohmann::json& entries = report_field(c, v, "entries", "entries");
  if (!kinds.is_array() || !entries.is_array())
    throw InputError(c.path, 0, "entries", "expected lists of fault kinds and entries");
  std::string html =
      "<section id=\"coverage\">\n<h2>Coverage of the hybrid automaton</h2>\n<p>Over " +
      general(report_number(c, v, "trials", "trials")) +
      " trials: each command outcome of the model (probability p) seen in the true modes, how "
      "often, in brackets how often the MAP mode caught it, the mean delay, and per fault.</p>\n"
      "<table>\n<thead><tr><th>command</th><th>outcome</th><th>p</th><th>seen (caught)</th>"
      "<th>delay</th>";
  for (const nlohmann::json& kind : kinds)
    html +=
        "<th>" + escape_html(kind.is_string() ? kind.get<std::string>() : kind.dump()) + "</th>";
  html += "</tr></thead>\n<tbody>\n";
  auto outcome_name = [&](const nlohmann::json& e, const std::string& field) {
    return report_string(c, e, "from", field + ".from") + " -> " +
           report_string(c, e, "to", field + ".to");
  };
  for (size_t i = 0; i < entries.size(); ++i) {
    const nlohmann::json& e = entries[i];
    const std::string field = "entries[" + std::to_string(i) + "]";
    const nlohmann::json& command = report_field(c, e, "command", field + ".command");
    const std::string name = command.is_string() ? command.get<std::string>() : "(start)";
    const nlohmann::json& all = report_field(c, e, "all", field + ".all");
    const nlohmann::json& delay = report_field(c, all, "mean_delay_s", field + ".all.mean_delay_s");
    html += "<tr data-coverage=\"" + escape_html(name + " " + outcome_name(e, field)) + "\"><td>" +
            escape_html(name) + "</td><td>" + escape_html(outcome_name(e, field)) +
            "</td><td class=\"num\">" +
            general(report_number(c, e, "model_probability", field + ".model_probability")) +
            "</td><td class=\"num\">" + coverage_count(c, all, field + ".all") +
            "</td><td class=\"num\">" +
            (delay.is_number() ? two_digits(delay.get<double>()) + " s" : std::string("-")) +
            "</td>";
    for (const nlohmann::json& kind : kinds) {
      const std::string k = kind.is_string() ? kind.get<std::string>() : kind.dump();
      const bool has = e.contains("by_fault") && e["by_fault"].contains(k);
      html += "<td class=\"num\">" +
              (has ? coverage_count(c, e["by_fault"][k], field + ".by_fault." + k) : "0") + "</td>";
    }
    html += "</tr>\n";
  }
  html += "</tbody></table>\n";
  if (v.contains("never_exercised") && v["never_exercised"].is_array() &&
      !v["never_exercised"].empty()) {
    const nlohmann::json& never = v["never_exercised"];
    html += "<p id=\"never-exercised\">Never exercised (" + std::to_string(never.size()) +
            " of the model's outcomes): ";
    for (size_t i = 0; i < never.size(); ++i) {
      const std::string field = "never_exercised[" + std::to_string(i) + "]";
      const nlohmann::json& command = report_field(c, never[i], "command", field + ".command");
      html += std::string(i ? ", " : "") +
              escape_html((command.is_string() ? command.get<std::string>() : "(start)") + " " +
                          outcome_name(never[i], field));
    }
    html += ".</p>\n";
  }
  return html + "</section>\n";
}

}  // namespace

std::string campaign_report_html(const CampaignOutput& o, const std::string& base) {
  std::string body = header_html(o);
  body += fig14_requirements(o) ? requirements_section_html(o.fig14, true)
                                : requirements_section_html(o.summary);
  body += properties_section_html(o.summary);
  body += sequential_and_errors_html(o.summary);
  if (o.fig14.present()) body += fig14_html(o);
  if (!o.map_errors.empty()) body += map_error_html(o);
  if (o.counterexample.present()) body += counterexample_html(o, base);
  if (o.has_failure_list) body += failures_html(o, base);
  if (!o.parameters.empty() || !o.campaign_text.empty()) body += parameters_html(o);
  if (o.coverage.present()) body += coverage_html(o);
  body += overview_section_html(o.summary, o.timing, o.campaign);
  body += "<p class=\"note\">Written by handover from " + escape_html(o.directory) + ".</p>\n";
  return html_document("Campaign '" + o.name + "'", body);
}

WrittenReport write_campaign_report(const std::string& directory, const std::string& path) {
  const CampaignOutput output = read_campaign_output(directory);
  check_writable(path);
  const fs::path from = fs::absolute(fs::path(path)).parent_path().lexically_normal();
  const fs::path to = fs::absolute(fs::path(directory)).lexically_normal();
  std::string base = to.lexically_relative(from).string();
  while (base.size() > 1 && base.back() == '/') base.pop_back();
  if (base.empty()) base = ".";
  const std::string html = campaign_report_html(output, base);
  AtomicFile file(path);
  file.stream() << html;
  file.commit();
  const nlohmann::json& summary = output.summary.value;
  const nlohmann::json& judged = fig14_requirements(output) ? output.fig14.value : summary;
  return {path, html.size(), summary["properties"].size(),
          judged.contains("requirements") ? judged["requirements"].size() : 0,
          output.failing_trials};
}

}  // namespace handover
