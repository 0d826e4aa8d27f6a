#include "campaign/campaign_diff.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "campaign/trial_log.hpp"

namespace handover {
namespace {

struct Counts {
  uint64_t successes = 0, trials = 0;
};

std::map<std::string, Counts> property_counts(const nlohmann::json& summary, const char* side) {
  if (!summary.is_object() || !summary.contains("properties") || !summary["properties"].is_object())
    throw std::invalid_argument(std::string("campaign ") + side +
                                ": not a campaign summary (no \"properties\" object)");
  std::map<std::string, Counts> counts;
  for (const auto& [name, value] : summary["properties"].items()) {
    try {
      counts[name] = {value.at("successes").get<uint64_t>(), value.at("trials").get<uint64_t>()};
    } catch (const nlohmann::json::exception& error) {
      throw std::invalid_argument(std::string("campaign ") + side + ": property '" + name +
                                  "': " + error.what());
    }
  }
  return counts;
}

std::string signed_percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.2f", 100.0 * fraction);
  return text;
}

}  // namespace

const char* to_string(Change change) {
  switch (change) {
    case Change::none:
      return "no significant change";
    case Change::regression:
      return "REGRESSION";
    case Change::improvement:
      return "improvement";
  }
  return "unknown";
}

CampaignDiff diff_campaigns(const nlohmann::json& summary_a, const nlohmann::json& summary_b,
                            const std::vector<MeanSamples>& means, double confidence) {
  CampaignDiff diff;
  diff.confidence = confidence;
  const auto a = property_counts(summary_a, "A"), b = property_counts(summary_b, "B");
  for (const auto& [name, ca] : a) {
    const auto found = b.find(name);
    if (found == b.end()) {
      diff.only_in_a.push_back(name);
      continue;
    }
    const Counts& cb = found->second;
    ProportionChange c;
    c.property = name;
    c.successes_a = ca.successes, c.trials_a = ca.trials;
    c.successes_b = cb.successes, c.trials_b = cb.trials;
    c.difference =
        newcombe_difference_interval(ca.successes, ca.trials, cb.successes, cb.trials, confidence);
    c.p_worse = fisher_exact_p_worse(ca.successes, ca.trials, cb.successes, cb.trials);
    c.p_better = fisher_exact_p_worse(cb.successes, cb.trials, ca.successes, ca.trials);
    c.gated = !is_indicator(name);
    diff.properties.push_back(c);
  }
  for (const auto& [name, cb] : b)
    if (!a.count(name)) diff.only_in_b.push_back(name);
  for (const MeanSamples& samples : means) {
    MeanChange c;
    c.name = samples.name;
    c.trials_a = samples.a.size(), c.trials_b = samples.b.size();
    c.welch = welch_comparison(samples.a, samples.b, confidence);
    c.mean_a = std::accumulate(samples.a.begin(), samples.a.end(), 0.0) / samples.a.size();
    c.mean_b = c.mean_a + c.welch.difference;
    c.p_better = welch_comparison(samples.b, samples.a, confidence).p_larger;
    diff.means.push_back(c);
  }

  // One family: every gated property and every mean, regressions and improvements each at
  // α = 1 − confidence.
  std::vector<double> worse, better;
  for (const ProportionChange& c : diff.properties)
    if (c.gated) worse.push_back(c.p_worse), better.push_back(c.p_better);
  for (const MeanChange& c : diff.means)
    worse.push_back(c.welch.p_larger), better.push_back(c.p_better);
  const std::vector<bool> regressed = holm_rejections(worse, 1.0 - confidence);
  const std::vector<bool> improved = holm_rejections(better, 1.0 - confidence);
  size_t i = 0;
  auto verdict = [&] {
    const Change change = regressed[i]  ? Change::regression
                          : improved[i] ? Change::improvement
                                        : Change::none;
    ++i;
    return change;
  };
  for (ProportionChange& c : diff.properties)
    if (c.gated) c.change = verdict();
  for (MeanChange& c : diff.means) c.change = verdict();
  return diff;
}

bool CampaignDiff::regressed() const {
  for (const ProportionChange& c : properties)
    if (c.change == Change::regression) return true;
  for (const MeanChange& c : means)
    if (c.change == Change::regression) return true;
  return false;
}

std::string CampaignDiff::table() const {
  std::ostringstream text;
  size_t width = 8;
  for (const ProportionChange& c : properties) width = std::max(width, c.property.size());
  for (const MeanChange& c : means) width = std::max(width, c.name.size());
  const int w = static_cast<int>(width);
  char line[512];
  std::snprintf(line, sizeof line, "%-*s  %12s  %12s  %-27s  %9s  %s\n", w, "property", "A", "B",
                "B - A (points, interval)", "p (worse)", "verdict");
  text << line;
  for (const ProportionChange& c : properties) {
    const std::string sa = std::to_string(c.successes_a) + "/" + std::to_string(c.trials_a);
    const std::string sb = std::to_string(c.successes_b) + "/" + std::to_string(c.trials_b);
    const double pa = static_cast<double>(c.successes_a) / c.trials_a;
    const double pb = static_cast<double>(c.successes_b) / c.trials_b;
    const std::string interval = signed_percent(pb - pa) + " [" +
                                 signed_percent(c.difference.lower) + ", " +
                                 signed_percent(c.difference.upper) + "]";
    std::snprintf(line, sizeof line, "%-*s  %12s  %12s  %-27s  %9.3g  %s\n", w, c.property.c_str(),
                  sa.c_str(), sb.c_str(), interval.c_str(), c.p_worse,
                  c.gated ? to_string(c.change) : "(indicator, not gated)");
    text << line;
  }
  if (!means.empty()) {
    std::snprintf(line, sizeof line, "%-*s  %12s  %12s  %-27s  %9s  %s\n", w,
                  "mean (larger is worse)", "A", "B", "B - A (interval)", "p (worse)", "verdict");
    text << line;
  }
  for (const MeanChange& c : means) {
    char a[32], b[32], interval[96];
    std::snprintf(a, sizeof a, "%.3f", c.mean_a);
    std::snprintf(b, sizeof b, "%.3f", c.mean_b);
    std::snprintf(interval, sizeof interval, "%+.3f [%+.3f, %+.3f]", c.welch.difference,
                  c.welch.lower, c.welch.upper);
    std::snprintf(line, sizeof line, "%-*s  %12s  %12s  %-27s  %9.3g  %s\n", w, c.name.c_str(), a,
                  b, interval, c.welch.p_larger, to_string(c.change));
    text << line;
  }
  for (const std::string& name : only_in_a) text << "only in A: " << name << "\n";
  for (const std::string& name : only_in_b) text << "only in B: " << name << "\n";
  int regressions = 0, improvements = 0;
  for (const ProportionChange& c : properties)
    regressions += c.change == Change::regression, improvements += c.change == Change::improvement;
  for (const MeanChange& c : means)
    regressions += c.change == Change::regression, improvements += c.change == Change::improvement;
  text << regressions << " significant regression" << (regressions == 1 ? "" : "s") << ", "
       << improvements << " significant improvement" << (improvements == 1 ? "" : "s")
       << " (one-sided Fisher exact tests for the properties, Welch for the means, Holm-corrected "
          "so that the chance of any false alarm is at most "
       << 100.0 * (1.0 - confidence) << " %; intervals at " << 100.0 * confidence << " %)\n";
  return text.str();
}

nlohmann::json CampaignDiff::to_json() const {
  nlohmann::json json = {{"confidence", confidence}, {"regressed", regressed()}};
  json["properties"] = nlohmann::json::array();
  for (const ProportionChange& c : properties)
    json["properties"].push_back({{"property", c.property},
                                  {"a", {{"successes", c.successes_a}, {"trials", c.trials_a}}},
                                  {"b", {{"successes", c.successes_b}, {"trials", c.trials_b}}},
                                  {"difference_interval", {c.difference.lower, c.difference.upper}},
                                  {"p_worse", c.p_worse},
                                  {"p_better", c.p_better},
                                  {"gated", c.gated},
                                  {"change", c.gated ? to_string(c.change) : "indicator"}});
  json["means"] = nlohmann::json::array();
  for (const MeanChange& c : means)
    json["means"].push_back({{"name", c.name},
                             {"a", {{"mean", c.mean_a}, {"trials", c.trials_a}}},
                             {"b", {{"mean", c.mean_b}, {"trials", c.trials_b}}},
                             {"difference_interval", {c.welch.lower, c.welch.upper}},
                             {"p_worse", c.welch.p_larger},
                             {"p_better", c.p_better},
                             {"change", to_string(c.change)}});
  json["only_in_a"] = only_in_a;
  json["only_in_b"] = only_in_b;
  return json;
}

}  // namespace handover
