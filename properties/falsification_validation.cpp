#include "properties/falsification_validation.hpp"

#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

#include "campaign/trial_executor.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"

namespace handover {
namespace {

const std::vector<std::string> kRunColumns = {"property",  "optimiser",   "seed",
                                              "trial",     "simulations", "first_failure",
                                              "falsified", "robustness"};

struct ValidationRow {
  ValidationResult result;
  TrialParameters parameters;
};

uint64_t parse_count(const CsvTable& table, const CsvRow& row, int column) {
  const double value = parse_number(table, row, column);
  if (value < 0.0 || value != std::floor(value))
    throw InputError(table.file, row.line, table.header[column],
                     "'" + row.fields[column] + "' is not a whole number");
  return static_cast<uint64_t>(value);
}

std::vector<ValidationRow> falsified_rows(const HandoverCampaign& campaign, const CsvTable& table,
                                          uint64_t* not_falsified) {
  const std::set<std::string> run_columns(kRunColumns.begin(), kRunColumns.end());
  const TrialParameters nominal = campaign.draw_parameters(0);
  for (const std::string& name : table.header)
    if (!run_columns.count(name) && !nominal.count(name))
      throw InputError(table.file, 0, name,
                       "is no parameter of campaign '" + campaign.config().name + "'");
  for (const auto& [name, value] : nominal) table.column(name);  // each parameter has a column
  const int property = table.column("property");
  const int trial = table.column("trial");
  const int falsified = table.column("falsified");
  const int robustness = table.column("robustness");
  std::vector<ValidationRow> rows;
  for (const CsvRow& row : table.rows) {
    const std::string& flag = row.fields[falsified];
    if (flag != "0" && flag != "1")
      throw InputError(table.file, row.line, "falsified", "'" + flag + "' is neither 0 nor 1");
    if (flag == "0") {
      ++*not_falsified;
      continue;
    }
    ValidationRow parsed;
    parsed.result.line = row.line;
    parsed.result.property = row.fields[property];
    parsed.result.trial = parse_count(table, row, trial);
    parsed.result.recorded = row.fields[robustness];
    for (const auto& [name, value] : nominal)
      parsed.parameters[name] = parse_number(table, row, table.column(name));
    rows.push_back(std::move(parsed));
  }
  return rows;
}

}  // namespace

void write_validation_csv(const FalsificationReport& report, std::ostream& out) {
  for (size_t i = 0; i < kRunColumns.size(); ++i) out << (i ? "," : "") << kRunColumns[i];
  if (!report.runs.empty())
    for (const auto& [name, value] : report.runs.front().found.parameters) out << ',' << name;
  out << '\n';
  for (const FalsificationRun& run : report.runs) {
    const CampaignFalsification& f = run.found;
    out << f.property << ',' << to_string(f.optimiser) << ',' << f.seed << ',' << f.trial << ','
        << f.evaluations << ',' << (f.first_failure ? std::to_string(*f.first_failure) : "") << ','
        << (f.robustness < 0.0 ? 1 : 0) << ',' << format_number(f.robustness);
    for (const auto& [name, value] : f.parameters) out << ',' << format_number(value);
    out << '\n';
  }
}

bool ValidationSummary::all_fail_again() const {
  for (const ValidationResult& r : results)
    if (!r.fails_again()) return false;
  return true;
}

std::string ValidationSummary::table() const {
  std::ostringstream out;
  out << std::left << std::setw(6) << "line" << std::setw(40) << "property" << std::setw(7)
      << "trial" << std::setw(24) << "robustness found" << std::setw(24) << "re-simulated"
      << "verdict\n";
  for (const ValidationResult& r : results)
    out << std::setw(6) << r.line << std::setw(40) << r.property << std::setw(7) << r.trial
        << std::setw(24) << r.recorded << std::setw(24) << format_number(r.robustness)
        << (r.fails_again() ? "fails again" : "DOES NOT FAIL AGAIN") << '\n';
  return out.str();
}

ValidationSummary validate_falsifications(const HandoverCampaign& campaign,
                                          const std::string& csv_path, int threads) {
  ValidationSummary summary;
  std::vector<ValidationRow> rows =
      falsified_rows(campaign, read_csv(csv_path), &summary.not_falsified);
  ThreadTrialExecutor executor(threads, [&](uint64_t i) {
    return campaign.run(rows[i].result.trial, rows[i].parameters).outcome;
  });
  const std::vector<TrialOutcome> outcomes = run_trials_in_order(executor, rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    rows[i].result.robustness = checked_robustness(outcomes[i], rows[i].result.property);
    summary.results.push_back(rows[i].result);
  }
  return summary;
}

}  // namespace handover
