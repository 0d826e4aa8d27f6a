#include "properties/estimate_signals.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/modes.hpp"

namespace handover {
namespace {

const char kStatePrefix[] = "est_";
// The trailing window of nees_average: 50 estimator steps of 0.1 s.
constexpr double kNeesWindow_s = 5.0;
const char kProbabilityPrefix[] = "p_";

bool starts_with(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

// Euclidean distance per sample between two triples of numeric columns.
std::vector<double> distance_m(const SignalTable& table, const std::string& a_prefix,
                               const std::string& b_prefix) {
  std::vector<double> distances(table.size(), 0.0);
  for (const char* axis : {"x", "y", "z"}) {
    const std::vector<double>& a = table.numeric(a_prefix + axis);
    const std::vector<double>& b = table.numeric(b_prefix + axis);
    for (std::size_t i = 0; i < distances.size(); ++i)
      distances[i] += (a[i] - b[i]) * (a[i] - b[i]);
  }
  for (double& distance : distances) distance = std::sqrt(distance);
  return distances;
}

void add_map_mode(std::vector<int> map_modes, SignalTable* table) {
  std::vector<std::string> categories;
  for (GraspMode mode : kGraspModes) categories.emplace_back(to_string(mode));
  table->add_mode("map_mode", std::move(categories), std::move(map_modes));
}

void add_estimate_error(SignalTable* table) {
  if (table->numeric_index("est_x") >= 0 && table->numeric_index("est_y") >= 0 &&
      table->numeric_index("est_z") >= 0)
    table->add_numeric("estimate_error", distance_m(*table, kStatePrefix, "pos_"));
}

// NEES of the estimate against the plant's true state (plants/true_state.hpp) per sample: the
// sum over the axes of eᵀ P⁻¹ e, e = (est_s − true_s, est_vs − true_vs), P the recorded 2×2
// covariance block. None unless the table has all of those columns.
void add_nees(SignalTable* table) {
  const std::vector<std::string> axes = {"x", "y", "z"};
  for (const std::string& s : axes)
    for (const std::string& name :
         {kStatePrefix + s, kStatePrefix + ("v" + s), "true_" + s, "true_v" + s,
          "cov_" + s + "_" + s, "cov_" + s + "_v" + s, "cov_v" + s + "_v" + s})
      if (table->numeric_index(name) < 0) return;
  std::vector<double> nees(table->size(), 0.0);
  for (const std::string& s : axes) {
    const auto& position = table->numeric(kStatePrefix + s);
    const auto& velocity = table->numeric(kStatePrefix + ("v" + s));
    const auto& true_position = table->numeric("true_" + s);
    const auto& true_velocity = table->numeric("true_v" + s);
    const auto& a = table->numeric("cov_" + s + "_" + s);
    const auto& b = table->numeric("cov_" + s + "_v" + s);
    const auto& c = table->numeric("cov_v" + s + "_v" + s);
    for (std::size_t i = 0; i < nees.size(); ++i) {
      const double ep = position[i] - true_position[i], ev = velocity[i] - true_velocity[i];
      // [ep ev] [a b; b c]⁻¹ [ep ev]ᵀ with the inverse [c −b; −b a] / (ac − b²).
      nees[i] +=
          (c[i] * ep * ep - 2.0 * b[i] * ep * ev + a[i] * ev * ev) / (a[i] * c[i] - b[i] * b[i]);
    }
  }
  // Its mean over the samples of the trailing window (t − W, t]: a consistent estimator's
  // 6-dimensional NEES averaged over n samples lies in the χ²(6n)/n interval (docs/properties.md).
  std::vector<double> average(nees.size());
  const std::vector<double>& times_s = table->times_s();
  double sum = 0.0;
  for (std::size_t i = 0, first = 0; i < nees.size(); ++i) {
    sum += nees[i];
    while (times_s[first] <= times_s[i] - kNeesWindow_s) sum -= nees[first++];
    average[i] = sum / static_cast<double>(i - first + 1);
  }
  table->add_numeric("nees", std::move(nees));
  table->add_numeric("nees_average", std::move(average));
}

}  // namespace

SignalTable make_run_signal_table(const Trace& trace, bool recorded_estimates) {
  const int map_column = trace.extra_column("map_mode_index");
  Trace kept = trace;
  if (!recorded_estimates && map_column >= 0) {
    kept.extra_columns.clear();
    kept.extra_values.clear();
    for (size_t c = 0; c < trace.extra_columns.size(); ++c) {
      const std::string& name = trace.extra_columns[c];
      if (is_estimate_signal(name) || name == "map_mode_index") continue;
      std::vector<double> values;
      for (size_t row = 0; row < trace.samples.size(); ++row) values.push_back(trace.extra(row, c));
      kept.add_extra_column(name, values);
    }
  }
  SignalTable table = make_signal_table(kept);
  table.add_numeric("tracking_error", distance_m(table, "pos_", "xd2_"));
  if (recorded_estimates && map_column >= 0) {
    std::vector<int> map_modes;
    for (size_t row = 0; row < trace.samples.size(); ++row)
      map_modes.push_back(static_cast<int>(std::lround(trace.extra(row, map_column))));
    add_map_mode(std::move(map_modes), &table);
    add_estimate_error(&table);
    add_nees(&table);
  }
  return table;
}

void add_estimate_signals(const std::string& estimates_path, SignalTable* table) {
  const CsvTable csv = read_csv(estimates_path);
  const int time_column = csv.column("time");
  const int map_column = csv.column("map_mode");
  const std::vector<double>& trace_times_s = table->times_s();
  if (csv.rows.size() != trace_times_s.size()) {
    const int line = csv.rows.empty() ? 1 : csv.rows.back().line;
    throw InputError(estimates_path, line, "",
                     "has " + std::to_string(csv.rows.size()) + " samples but the trace has " +
                         std::to_string(trace_times_s.size()) +
                         "; estimates must come from this trace");
  }

  std::vector<int> map_modes(csv.rows.size());
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const CsvRow& row = csv.rows[i];
    const double time_s = parse_number(csv, row, time_column);
    // est.csv times are written to round-trip, so the same trace gives equal times exactly.
    if (time_s != trace_times_s[i])
      throw InputError(estimates_path, row.line, "time",
                       "time " + format_number(time_s) + " differs from the trace's " +
                           format_number(trace_times_s[i]) + " at sample " + std::to_string(i) +
                           "; estimates must come from this trace");
    const std::optional<GraspMode> mode = parse_grasp_mode(row.fields[map_column]);
    if (!mode)
      throw InputError(
          estimates_path, row.line, "map_mode",
          "unknown mode '" + row.fields[map_column] + "'; expected one of " + grasp_mode_names());
    map_modes[i] = static_cast<int>(*mode);
  }

  // Probabilities and captured mass keep their names; the other columns are states.
  const int captured_column = csv.column("captured_mass");
  // Older est.csv files have no recovered column.
  const bool has_recovered =
      std::find(csv.header.begin(), csv.header.end(), "recovered") != csv.header.end();
  const int recovered_column = has_recovered ? csv.column("recovered") : -1;
  auto column_or_none = [&](const char* name) {
    return std::find(csv.header.begin(), csv.header.end(), name) != csv.header.end()
               ? csv.column(name)
               : -1;
  };
  const int fit_column = column_or_none("model_fit");
  const int explains_column = column_or_none("model_explains_data");
  std::vector<std::pair<std::string, int>> numeric_columns;
  for (int c = 0; c < static_cast<int>(csv.header.size()); ++c) {
    if (c == time_column || c == map_column) continue;
    const std::string& name = csv.header[c];
    const bool keeps_name = c == captured_column || c == recovered_column || c == fit_column ||
                            c == explains_column || starts_with(name, kProbabilityPrefix);
    numeric_columns.emplace_back(keeps_name ? name : kStatePrefix + name, c);
  }
  add_map_mode(std::move(map_modes), table);
  for (const auto& [name, column] : numeric_columns) {
    std::vector<double> values(csv.rows.size());
    for (std::size_t i = 0; i < csv.rows.size(); ++i)
      values[i] = parse_number(csv, csv.rows[i], column);
    table->add_numeric(name, std::move(values));
  }
  add_estimate_error(table);
}

bool is_estimate_signal(std::string_view name) {
  return name == "map_mode" || name == "captured_mass" || name == "recovered" ||
         name == "model_fit" || name == "model_explains_data" || name == "estimate_error" ||
         starts_with(name, "nees") || starts_with(name, "cov_") ||
         starts_with(name, kProbabilityPrefix) || starts_with(name, kStatePrefix);
}

}  // namespace handover
