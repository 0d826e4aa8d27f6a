#include "properties/falsification_report.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <sstream>

namespace handover {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

FalsificationRates rates_of(const std::string& property,
                            const std::vector<FalsificationRun>& runs) {
  FalsificationRates rates;
  rates.property = property;
  std::vector<uint64_t> simulations;
  for (const FalsificationRun& run : runs) {
    if (run.found.property != property) continue;
    ++rates.runs;
    rates.wall_time_s += run.wall_time_s;
    if (run.found.first_failure) simulations.push_back(*run.found.first_failure);
  }
  rates.falsified = simulations.size();
  if (simulations.empty()) return rates;
  std::sort(simulations.begin(), simulations.end());
  for (uint64_t s : simulations) rates.mean_simulations += double(s) / simulations.size();
  const size_t middle = simulations.size() / 2;
  rates.median_simulations = simulations.size() % 2
                                 ? double(simulations[middle])
                                 : (simulations[middle - 1] + simulations[middle]) / 2.0;
  rates.min_simulations = simulations.front();
  rates.max_simulations = simulations.back();
  return rates;
}

}  // namespace

std::vector<FalsificationRates> FalsificationReport::rates() const {
  std::vector<FalsificationRates> all;
  for (const FalsificationRun& run : runs)
    if (all.empty() || all.back().property != run.found.property)
      all.push_back(rates_of(run.found.property, runs));
  return all;
}

std::string FalsificationReport::table() const {
  std::ostringstream out;
  out << "Optimiser " << to_string(optimiser) << ", budget " << budget
      << " simulations per run; simulations to the first falsification over the falsified runs:\n"
      << std::left << std::setw(40) << "property" << std::right << std::setw(11) << "falsified"
      << std::setw(8) << "mean" << std::setw(8) << "median" << std::setw(6) << "min" << std::setw(6)
      << "max" << std::setw(10) << "wall s" << '\n';
  for (const FalsificationRates& r : rates()) {
    out << std::left << std::setw(40) << r.property << std::right << std::setw(11)
        << (std::to_string(r.falsified) + "/" + std::to_string(r.runs));
    if (r.falsified)
      out << std::fixed << std::setprecision(1) << std::setw(8) << r.mean_simulations
          << std::setw(8) << r.median_simulations << std::setw(6) << r.min_simulations
          << std::setw(6) << r.max_simulations;
    else
      out << std::setw(8) << "-" << std::setw(8) << "-" << std::setw(6) << "-" << std::setw(6)
          << "-";
    out << std::fixed << std::setprecision(1) << std::setw(10) << r.wall_time_s << '\n';
  }
  return out.str();
}

nlohmann::json FalsificationReport::to_json() const {
  nlohmann::json json = {{"optimiser", to_string(optimiser)},
                         {"budget", budget},
                         {"wall_time_s", wall_time_s},
                         {"properties", nlohmann::json::array()},
                         {"runs", nlohmann::json::array()}};
  for (const FalsificationRates& r : rates())
    json["properties"].push_back({{"property", r.property},
                                  {"runs", r.runs},
                                  {"falsified", r.falsified},
                                  {"mean_simulations", r.mean_simulations},
                                  {"median_simulations", r.median_simulations},
                                  {"min_simulations", r.min_simulations},
                                  {"max_simulations", r.max_simulations},
                                  {"wall_time_s", r.wall_time_s}});
  for (const FalsificationRun& run : runs) {
    nlohmann::json one = run.found.to_json();
    one["wall_time_s"] = run.wall_time_s;
    json["runs"].push_back(std::move(one));
  }
  return json;
}

FalsificationReport run_falsification_report(const HandoverCampaign& campaign,
                                             const FalsificationReportOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FalsificationReport report;
  report.optimiser = options.search.optimiser;
  report.budget = options.search.max_evaluations;
  report.runs.resize(options.properties.size() * options.repetitions);
  const bool alone = report.runs.size() == 1;
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(size_t{0}, report.runs.size(), [&](size_t job) {
      const auto run_start = std::chrono::steady_clock::now();
      FalsificationOptions search = options.search;
      search.seed += job % options.repetitions;
      FalsificationRun& run = report.runs[job];
      run.found = falsify(campaign, options.properties[job / options.repetitions], options.trial,
                          search, alone ? options.threads : 1);
      run.wall_time_s = seconds_since(run_start);
    });
  });
  report.wall_time_s = seconds_since(start);
  return report;
}

}  // namespace handover
