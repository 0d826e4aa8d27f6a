#include "campaign/campaign_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "campaign/html.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"

namespace handover {
namespace {

std::string count_text(uint64_t value) { return std::to_string(value); }

std::string interval_text(double lower, double upper, int digits = 4) {
  return "[" + fixed(lower, digits) + ", " + fixed(upper, digits) + "]";
}

std::string threshold_text(double threshold) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", threshold);
  return text;
}

std::string seconds_text(double seconds) {
  return seconds >= 100 ? fixed(seconds, 0) + " s"
         : seconds >= 1 ? fixed(seconds, 2) + " s"
                        : fixed(seconds * 1e3, 1) + " ms";
}

std::string row(const std::string& name, const std::string& value, const std::string& id) {
  return "<tr><th scope=\"row\">" + escape_html(name) + "</th><td id=\"" + id + "\">" + value +
         "</td></tr>\n";
}

uint64_t report_count(const ReportJson& file, const nlohmann::json& object, const std::string& key,
                      const std::string& field) {
  const nlohmann::json& value = report_field(file, object, key, field);
  if (!value.is_number_unsigned() && !(value.is_number_integer() && value.get<int64_t>() >= 0))
    throw InputError(file.path, 0, field, "expected a count, found " + value.dump());
  return value.get<uint64_t>();
}

// The requirements' thresholds by property (the properties' charts mark them).
std::map<std::string, double> thresholds(const ReportJson& summary) {
  std::map<std::string, double> found;
  if (!summary.value.contains("requirements")) return found;
  for (const nlohmann::json& r : summary.value["requirements"]) {
    if (!r.is_object() || !r.contains("property") || !r["property"].is_string()) continue;
    for (const char* key : {"at_least", "at_most"})
      if (r.contains(key) && r[key].is_number()) found[r["property"]] = r[key].get<double>();
  }
  return found;
}

}  // namespace

ReportJson read_report_json(const std::string& path) {
  if (!std::filesystem::exists(path)) return {path, nullptr};
  const std::string text = read_text_file(path);
  try {
    ReportJson file{path, nlohmann::json::parse(text)};
    if (!file.value.is_object())
      throw InputError(path, 0, "",
                       "expected a JSON object, found " + std::string(file.value.type_name()));
    return file;
  } catch (const nlohmann::json::parse_error& error) {
    const size_t end = std::min<size_t>(error.byte == 0 ? 0 : error.byte - 1, text.size());
    const int line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
    throw InputError(path, line, "", std::string("not valid JSON: ") + error.what());
  }
}

const nlohmann::json& report_field(const ReportJson& file, const nlohmann::json& object,
                                   const std::string& key, const std::string& field) {
  if (!object.is_object() || !object.contains(key))
    throw InputError(file.path, 0, field, "missing");
  return object[key];
}

double report_number(const ReportJson& file, const nlohmann::json& object, const std::string& key,
                     const std::string& field) {
  const nlohmann::json& value = report_field(file, object, key, field);
  if (value.is_null()) return std::nan("");  // JSON has no NaN: a value no trial gave
  if (!value.is_number())
    throw InputError(file.path, 0, field, "expected a number, found " + value.dump());
  return value.get<double>();
}

std::string report_string(const ReportJson& file, const nlohmann::json& object,
                          const std::string& key, const std::string& field) {
  const nlohmann::json& value = report_field(file, object, key, field);
  if (!value.is_string())
    throw InputError(file.path, 0, field, "expected a string, found " + value.dump());
  return value.get<std::string>();
}

std::string overview_section_html(const ReportJson& summary, const ReportJson& timing,
                                  const ReportJson& campaign) {
  const nlohmann::json& s = summary.value;
  std::string html = "<section id=\"overview\">\n<h2>Campaign</h2>\n<table class=\"facts\">\n";
  if (campaign.present() && campaign.value.contains("campaign") &&
      campaign.value["campaign"].is_object() && campaign.value["campaign"].contains("file"))
    html += row("campaign file",
                "<code>" +
                    escape_html(report_string(campaign, campaign.value["campaign"], "file",
                                              "campaign.file")) +
                    "</code>",
                "campaign-file");
  html += row(
      "fingerprint",
      "<code>" + escape_html(report_string(summary, s, "fingerprint", "fingerprint")) + "</code>",
      "fingerprint");
  const nlohmann::json& plan = report_field(summary, s, "plan", "plan");
  html += row("plan", escape_html(report_string(summary, plan, "description", "plan.description")),
              "plan");
  html += row("trials the estimates use", count_text(report_count(summary, s, "trials", "trials")),
              "trials");
  html += row("confidence",
              fixed(100.0 * report_number(summary, s, "confidence", "confidence"), 0) +
                  " % (Clopper-Pearson)",
              "confidence");
  if (timing.present()) {
    const nlohmann::json& t = timing.value;
    html += row("trials run / resumed",
                count_text(report_count(timing, t, "trials_run", "trials_run")) + " run, " +
                    count_text(report_count(timing, t, "resumed_trials", "resumed_trials")) +
                    " resumed (this invocation)",
                "trials-run");
    html +=
        row("wall time",
            seconds_text(report_number(timing, t, "wall_time_s", "wall_time_s")) + ", " +
                fixed(report_number(timing, t, "trials_per_s", "trials_per_s"), 1) + " trials/s",
            "wall-time");
    html += row(
        "trial time",
        "mean " + seconds_text(report_number(timing, t, "mean_trial_time_s", "mean_trial_time_s")) +
            ", max " +
            seconds_text(report_number(timing, t, "max_trial_time_s", "max_trial_time_s")),
        "trial-time");
  }
  return html + "</table>\n</section>\n";
}

std::string requirements_section_html(const ReportJson& summary, bool percent) {
  if (!summary.value.contains("requirements")) return "";
  const nlohmann::json& list = summary.value["requirements"];
  if (!list.is_array()) throw InputError(summary.path, 0, "requirements", "expected a list");
  std::map<std::string, int> counts;
  std::string rows;
  const int digits = percent ? 2 : 4;
  const std::string unit = percent ? " %" : "";
  for (size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& r = list[i];
    const std::string field = "requirements[" + std::to_string(i) + "]";
    const std::string property = report_string(summary, r, "property", field + ".property");
    const bool at_least = r.is_object() && r.contains("at_least");
    const double threshold = report_number(summary, r, at_least ? "at_least" : "at_most",
                                           field + (at_least ? ".at_least" : ".at_most"));
    const std::string verdict = report_string(summary, r, "verdict", field + ".verdict");
    const nlohmann::json& interval = report_field(summary, r, "interval", field + ".interval");
    const double lower = report_number(summary, interval, "lower", field + ".interval.lower");
    const double upper = report_number(summary, interval, "upper", field + ".interval.upper");
    const double estimate = report_number(summary, r, "estimate", field + ".estimate");
    ++counts[verdict];
    std::string decide;
    if (verdict == "undecided") {
      const nlohmann::json& more = report_field(summary, r, "trials_to_decide", field);
      decide = more.is_number() ? "about " + more.dump() + " more trials would decide it"
                                : std::string("more trials at this ") +
                                      (percent ? "mean and spread" : "rate") + " cannot decide it";
    }
    rows += "<tr data-requirement=\"" + escape_html(property) + "\" data-verdict=\"" +
            escape_html(verdict) + "\"><td><code>" + escape_html(property) + "</code> " +
            (at_least ? "&ge; " : "&le; ") + threshold_text(threshold) + unit +
            "</td><td class=\"num\">" + fixed(estimate, digits) + unit + "</td><td class=\"num\">" +
            interval_text(lower, upper, digits) + "</td><td>" +
            interval_svg(estimate, lower, upper, threshold,
                         percent ? std::max(2.0 * threshold, 1.0) : 1.0) +
            "</td><td class=\"verdict " + escape_html(verdict) + "\">" + escape_html(verdict) +
            "</td><td>" + escape_html(decide) + "</td></tr>\n";
  }
  std::string html = "<section id=\"requirements\">\n<h2>Requirements</h2>\n<p id=\"verdicts\">" +
                     std::to_string(counts["met"]) + " met, " + std::to_string(counts["violated"]) +
                     " violated, " + std::to_string(counts["undecided"]) +
                     " undecided. Met: the interval's lower bound is at least the threshold "
                     "(at most: its upper bound at most); violated: it lies wholly on the other "
                     "side; undecided: it holds the threshold.</p>\n";
  return html +
         "<table>\n<thead><tr><th>requirement</th><th>estimate</th><th>interval</th>"
         "<th></th><th>verdict</th><th></th></tr></thead>\n<tbody>\n" +
         rows + "</tbody></table>\n</section>\n";
}

std::string properties_section_html(const ReportJson& summary) {
  const nlohmann::json& properties =
      report_field(summary, summary.value, "properties", "properties");
  if (!properties.is_object())
    throw InputError(summary.path, 0, "properties", "expected a mapping of properties");
  const std::map<std::string, double> marks = thresholds(summary);
  std::string html =
      "<section id=\"properties\">\n<h2>Properties</h2>\n<p>Each property's success probability: "
      "the fraction of the trials that report it in which it held, with its Clopper-Pearson "
      "interval (the bar; a vertical line marks a requirement's threshold). <code>outcome."
      "*</code> rows are indicators (how trials ended), not requirements.</p>\n"
      "<table>\n<thead><tr><th>property</th><th>successes/trials</th><th>estimate</th>"
      "<th>interval</th><th></th></tr></thead>\n<tbody>\n";
  for (const auto& [name, p] : properties.items()) {
    const std::string field = "properties." + name;
    const uint64_t successes = report_count(summary, p, "successes", field + ".successes");
    const uint64_t trials = report_count(summary, p, "trials", field + ".trials");
    const double estimate = report_number(summary, p, "estimate", field + ".estimate");
    const nlohmann::json& interval = report_field(summary, p, "interval", field + ".interval");
    const double lower = report_number(summary, interval, "lower", field + ".interval.lower");
    const double upper = report_number(summary, interval, "upper", field + ".interval.upper");
    const auto mark = marks.find(name);
    html += "<tr data-property=\"" + escape_html(name) + "\"" +
            (name.rfind("outcome.", 0) == 0 ? " class=\"indicator\"" : "") + "><td><code>" +
            escape_html(name) + "</code></td><td class=\"num\">" + count_text(successes) + "/" +
            count_text(trials) + "</td><td class=\"num\">" + fixed(estimate, 4) +
            "</td><td class=\"num\">" + interval_text(lower, upper) + "</td><td>" +
            interval_svg(estimate, lower, upper,
                         mark == marks.end() ? std::nullopt : std::optional(mark->second)) +
            "</td></tr>\n";
  }
  return html + "</tbody></table>\n</section>\n";
}

std::string sequential_and_errors_html(const ReportJson& summary) {
  const nlohmann::json& s = summary.value;
  std::string html;
  if (s.contains("sequential")) {
    const nlohmann::json& q = s["sequential"];
    html += "<section id=\"sequential\">\n<h2>Sequential test</h2>\n<p>On <code>" +
            escape_html(report_string(summary, q, "property", "sequential.property")) +
            "</code>: decision <strong id=\"sequential-decision\">" +
            escape_html(report_string(summary, q, "decision", "sequential.decision")) +
            "</strong> after " +
            count_text(report_count(summary, q, "trials", "sequential.trials")) +
            " trials (threshold " +
            fixed(report_number(summary, q, "threshold", "sequential.threshold"), 4) +
            ", indifference " +
            fixed(report_number(summary, q, "indifference", "sequential.indifference"), 4) +
            ").</p>\n</section>\n";
  }
  if (s.contains("errors")) {
    const nlohmann::json& list = s["errors"];
    if (!list.is_array()) throw InputError(summary.path, 0, "errors", "expected a list");
    html +=
        "<section id=\"errors\">\n<h2>Trials that threw</h2>\n<table>\n<thead><tr><th>trial"
        "</th><th>error</th><th>reproduce</th></tr></thead>\n<tbody>\n";
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string field = "errors[" + std::to_string(i) + "]";
      const uint64_t trial = report_count(summary, list[i], "trial", field + ".trial");
      html += "<tr data-error-trial=\"" + count_text(trial) + "\"><td>" + count_text(trial) +
              "</td><td>" +
              escape_html(report_string(summary, list[i], "error", field + ".error")) +
              "</td><td><code>" +
              (list[i].contains("reproduce")
                   ? escape_html(report_string(summary, list[i], "reproduce", field + ".reproduce"))
                   : "") +
              "</code></td></tr>\n";
    }
    html += "</tbody></table>\n</section>\n";
  }
  return html;
}

std::string html_document(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         escape_html(title) +
         "</title>\n<style>\n"
         "body{font-family:sans-serif;margin:1.5em auto;max-width:75em;padding:0 1em;"
         "color:#222;line-height:1.35}\n"
         "h1{font-size:1.5em}h2{font-size:1.2em;margin-top:1.6em;border-bottom:1px solid #ccc}\n"
         "table{border-collapse:collapse;margin:.5em 0}th,td{padding:2px 8px;text-align:left;"
         "vertical-align:middle}\n"
         "thead th{border-bottom:1px solid #888}tbody tr:nth-child(even){background:#f4f4f4}\n"
         "td.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}\n"
         "code,pre{font-family:monospace;font-size:.92em}pre{background:#f4f4f4;padding:.6em;"
         "white-space:pre-wrap;word-break:break-all}\n"
         "tr.indicator td{color:#555}.verdict{font-weight:bold}.met{color:#176b2c}"
         ".violated{color:#b00020}.undecided{color:#9a6700}\n"
         "svg .axis{stroke:#bbb;stroke-width:1}svg .band{fill:#8fb3de}svg .estimate{fill:#1d4f91}"
         "svg .threshold{stroke:#b00020;stroke-width:2}svg.bars rect{fill:#8fb3de}\n"
         "td.changed{background:#fff3c4}.note{color:#555;font-size:.92em}\n"
         "</style>\n</head>\n<body>\n" +
         body + "</body>\n</html>\n";
}

}  // namespace handover
