#pragma once
// The campaign-generic parts of a campaign's HTML report (properties/campaign_report_html.hpp
// assembles the page): the overview (name, fingerprint, trial counts, timing), the
// requirements' verdicts, every property's estimate with its Clopper-Pearson interval, the
// sequential test and the trials that threw, each from the JSON files a campaign writes
// (summary.json, timing.json, campaign.json). Every string from a file is HTML-escaped; the
// elements carry stable ids and data attributes (data-property, data-requirement) for tests.
#include <nlohmann/json.hpp>
#include <string>

namespace handover {

// One JSON file of a campaign's output: its path (for errors) and content (null when absent).
struct ReportJson {
  std::string path;
  nlohmann::json value;
  bool present() const { return !value.is_null(); }
};

// Reads `path` when it exists (else an absent ReportJson); malformed JSON is an InputError
// naming the file and the line.
ReportJson read_report_json(const std::string& path);

// Accessors that name the file and the field when a value is missing or of the wrong type.
const nlohmann::json& report_field(const ReportJson& file, const nlohmann::json& object,
                                   const std::string& key, const std::string& field);
double report_number(const ReportJson& file, const nlohmann::json& object, const std::string& key,
                     const std::string& field);
std::string report_string(const ReportJson& file, const nlohmann::json& object,
                          const std::string& key, const std::string& field);

// <section id="overview">: the campaign's name and file, fingerprint, plan, trial counts,
// confidence and timing (timing.json when present).
std::string overview_section_html(const ReportJson& summary, const ReportJson& timing,
                                  const ReportJson& campaign);
// <section id="requirements">: a row per requirement of `file`'s "requirements" (summary.json's,
// or fig14.json's with `percent`: on means in % of steps, drawn on [0, twice the threshold])
// with data-requirement and data-verdict, and the counts of each verdict; empty when it has
// none.
std::string requirements_section_html(const ReportJson& file, bool percent = false);
// <section id="properties">: a row per property (data-property) with successes/trials, the
// estimate, the interval and a chart of it (with a requirement's threshold).
std::string properties_section_html(const ReportJson& summary);
// The sequential test's decision and the trials that threw; empty when neither.
std::string sequential_and_errors_html(const ReportJson& summary);

// The whole page: <!DOCTYPE html>, inline CSS, `title` and `body`.
std::string html_document(const std::string& title, const std::string& body);

}  // namespace handover
