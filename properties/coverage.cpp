#include "properties/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace handover {
namespace {

std::string name(GraspMode mode) { return std::string(to_string(mode)); }

struct Window {
  size_t begin, end;  // samples [begin, end) carry the command
  HandCommand command;
};

}  // namespace

std::vector<CommandOutcome> command_outcomes(const Trace& trace,
                                             const std::vector<EstimateRow>& estimates) {
  const std::vector<TraceSample>& s = trace.samples;
  std::vector<GraspMode> mode;
  for (const TraceSample& sample : s) {
    if (!sample.mode) throw std::invalid_argument("command outcomes need a trace with true modes");
    mode.push_back(*sample.mode);
  }
  std::vector<size_t> changes;  // samples whose true mode differs from the one before
  for (size_t k = 1; k < s.size(); ++k)
    if (mode[k] != mode[k - 1]) changes.push_back(k);
  std::vector<Window> windows;
  for (size_t k = 0; k < s.size(); ++k)
    if (s[k].command &&
        (windows.empty() || windows.back().end != k || windows.back().command != *s[k].command))
      windows.push_back({k, k + 1, *s[k].command});
    else if (s[k].command)
      windows.back().end = k + 1;

  // Until the MAP mode first equals `to`, from sample `start` up to the next change after it.
  auto caught_after = [&](size_t start, GraspMode to) -> std::optional<double> {
    const auto next = std::upper_bound(changes.begin(), changes.end(), start);
    const size_t until = std::min(next == changes.end() ? s.size() : *next, estimates.size());
    for (size_t k = start; k < until; ++k)
      if (estimates[k].map_mode == static_cast<int>(to)) return s[k].time_s - s[start].time_s;
    return std::nullopt;
  };

  std::vector<CommandOutcome> outcomes;
  std::vector<bool> claimed(changes.size(), false);
  for (size_t w = 0; w < windows.size(); ++w) {
    const Window& window = windows[w];
    // A hand may act up to one window length late, but not in the next command's window.
    size_t reach = std::min(s.size(), 2 * window.end - window.begin);
    if (w + 1 < windows.size()) reach = std::min(reach, windows[w + 1].begin);
    const GraspMode from = mode[window.begin > 0 ? window.begin - 1 : 0];
    CommandOutcome outcome{std::string(to_string(window.command)), name(from), name(from), 0.0, {}};
    size_t start = window.begin;
    for (size_t c = 0; c < changes.size(); ++c)
      if (!claimed[c] && changes[c] >= window.begin && changes[c] < reach) {
        claimed[c] = true;
        start = changes[c];
        outcome.to = name(mode[start]);
        break;
      }
    outcome.start_s = s[start].time_s;
    outcome.caught_after_s = caught_after(start, mode[start]);
    outcomes.push_back(outcome);
  }
  for (size_t c = 0; c < changes.size(); ++c)
    if (!claimed[c]) {
      const size_t u = changes[c];
      outcomes.push_back(
          {"", name(mode[u - 1]), name(mode[u]), s[u].time_s, caught_after(u, mode[u])});
    }
  std::stable_sort(
      outcomes.begin(), outcomes.end(),
      [](const CommandOutcome& a, const CommandOutcome& b) { return a.start_s < b.start_s; });
  return outcomes;
}

nlohmann::json to_json(const std::vector<CommandOutcome>& outcomes) {
  nlohmann::json json = nlohmann::json::array();
  for (const CommandOutcome& o : outcomes)
    json.push_back({{"command", o.command},
                    {"from", o.from},
                    {"to", o.to},
                    {"start_s", o.start_s},
                    {"caught_after_s", o.caught_after_s ? nlohmann::json(*o.caught_after_s)
                                                        : nlohmann::json(nullptr)}});
  return json;
}

namespace {

std::vector<CommandOutcome> outcomes_from_json(const nlohmann::json& json, uint64_t trial) {
  std::vector<CommandOutcome> outcomes;
  try {
    for (const nlohmann::json& o : json) {
      CommandOutcome outcome{o.at("command").get<std::string>(),
                             o.at("from").get<std::string>(),
                             o.at("to").get<std::string>(),
                             o.at("start_s").get<double>(),
                             {}};
      if (!o.at("caught_after_s").is_null())
        outcome.caught_after_s = o.at("caught_after_s").get<double>();
      outcomes.push_back(outcome);
    }
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument("trial " + std::to_string(trial) +
                                ": malformed command_outcomes: " + error.what());
  }
  return outcomes;
}

void count(CoverageEntry::Count& count, const CommandOutcome& outcome) {
  ++count.occurrences;
  if (outcome.caught_after_s) ++count.caught, count.delay_sum_s += *outcome.caught_after_s;
}

std::string percent(const CoverageEntry::Count& c) {
  if (c.occurrences == 0) return "-";
  std::ostringstream text;
  text << c.occurrences << " (" << std::lround(100.0 * c.caught / c.occurrences) << " %)";
  return text.str();
}

}  // namespace

size_t Coverage::entry(const std::string& command, const std::string& from, const std::string& to) {
  for (size_t e = 0; e < entries.size(); ++e)
    if (entries[e].command == command && entries[e].from == from && entries[e].to == to) return e;
  entries.push_back({command, from, to, 0.0, {}, {}});
  return entries.size() - 1;
}

CoverageTally::CoverageTally(const PhaModel& model) : model_(model) {
  coverage_.fault_kinds = {"no fault"};
  for (int c = 0; c < static_cast<int>(model.commands.size()); ++c)
    for (int from = 0; from < model.mode_count(); ++from)
      for (int to = 0; to < model.mode_count(); ++to)
        if (model.transitions[c](from, to) > 0.0)
          coverage_.entries[coverage_.entry(model.commands[c], model.modes[from], model.modes[to])]
              .model_probability = model.transitions[c](from, to);
}

void CoverageTally::add(const TrialRecord& record) {
  const nlohmann::json& details = record.outcome.details;
  if (!details.contains("command_outcomes")) return;
  ++coverage_.trials;
  std::vector<std::string> faults;
  for (const nlohmann::json& fault : details.value("faults", nlohmann::json::array()))
    faults.push_back(fault.get<std::string>());
  if (faults.empty()) faults.push_back("no fault");
  for (const std::string& fault : faults)
    if (std::find(coverage_.fault_kinds.begin(), coverage_.fault_kinds.end(), fault) ==
        coverage_.fault_kinds.end())
      coverage_.fault_kinds.push_back(fault);
  for (const CommandOutcome& o : outcomes_from_json(details["command_outcomes"], record.index)) {
    if ((!o.command.empty() && model_.command_index(o.command) < 0) ||
        model_.mode_index(o.from) < 0 || model_.mode_index(o.to) < 0)
      throw std::invalid_argument("trial " + std::to_string(record.index) +
                                  ": a command outcome names a command or mode the model "
                                  "does not know: " +
                                  o.command + " " + o.from + " -> " + o.to);
    CoverageEntry& entry = coverage_.entries[coverage_.entry(o.command, o.from, o.to)];
    count(entry.all, o);
    for (const std::string& fault : faults) count(entry.by_fault[fault], o);
  }
}

std::vector<const CoverageEntry*> Coverage::never_exercised() const {
  std::vector<const CoverageEntry*> never;
  for (const CoverageEntry& entry : entries)
    if (entry.all.occurrences == 0) never.push_back(&entry);
  return never;
}

std::string Coverage::table() const {
  std::ostringstream text;
  text << "Coverage of the hybrid automaton over " << trials
       << " trials: each command outcome of the model (Table 1, probability p) seen in the true "
          "modes, how often, and in brackets how often the MAP mode caught it, also per fault\n";
  // Columns padded to their width; a row's trailing blanks cut.
  auto line = [&text](const std::vector<std::pair<std::string, int>>& cells) {
    std::ostringstream row;
    row << std::left;
    for (const auto& [cell, width] : cells) row << std::setw(width) << cell;
    std::string out = row.str();
    out.erase(out.find_last_not_of(' ') + 1);
    text << out << '\n';
  };
  std::vector<std::pair<std::string, int>> header = {
      {"command", 12}, {"outcome", 18}, {"p", 6}, {"seen (caught)", 15}, {"delay", 9}};
  for (const std::string& fault : fault_kinds) header.push_back({fault, 15});
  line(header);
  for (const CoverageEntry& e : entries) {
    if (e.all.occurrences == 0) continue;
    std::ostringstream p, delay;
    p << e.model_probability;
    if (e.all.caught > 0) delay << std::setprecision(2) << e.all.delay_sum_s / e.all.caught << " s";
    std::vector<std::pair<std::string, int>> row = {{e.command.empty() ? "(none)" : e.command, 12},
                                                    {e.from + " -> " + e.to, 18},
                                                    {p.str(), 6},
                                                    {percent(e.all), 15},
                                                    {delay.str().empty() ? "-" : delay.str(), 9}};
    for (const std::string& fault : fault_kinds) {
      auto found = e.by_fault.find(fault);
      row.push_back({found == e.by_fault.end() ? "-" : percent(found->second), 15});
    }
    line(row);
  }
  const std::vector<const CoverageEntry*> never = never_exercised();
  std::string listed;
  for (const CoverageEntry* e : never)
    listed += (listed.empty() ? " " : ", ") + e->command + ' ' + e->from + " -> " + e->to;
  text << "Never exercised (" << never.size()
       << " of the model's outcomes):" << (never.empty() ? " none" : listed) << ".\n";
  return text.str();
}

nlohmann::json Coverage::to_json() const {
  auto count_json = [](const CoverageEntry::Count& c) {
    nlohmann::json json = {{"occurrences", c.occurrences}, {"caught", c.caught}};
    json["mean_delay_s"] =
        c.caught > 0 ? nlohmann::json(c.delay_sum_s / c.caught) : nlohmann::json(nullptr);
    return json;
  };
  nlohmann::json json = {{"trials", trials}, {"fault_kinds", fault_kinds}};
  json["entries"] = nlohmann::json::array();
  json["never_exercised"] = nlohmann::json::array();
  for (const CoverageEntry& e : entries) {
    nlohmann::json entry = {
        {"command", e.command.empty() ? nlohmann::json(nullptr) : nlohmann::json(e.command)},
        {"from", e.from},
        {"to", e.to},
        {"model_probability", e.model_probability}};
    if (e.all.occurrences == 0) {
      json["never_exercised"].push_back(entry);
      continue;
    }
    entry["all"] = count_json(e.all);
    for (const auto& [fault, c] : e.by_fault) entry["by_fault"][fault] = count_json(c);
    json["entries"].push_back(entry);
  }
  return json;
}

}  // namespace handover
