#include "campaign/rare_event.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "campaign/statistics.hpp"
#include "core/random.hpp"

namespace handover {
namespace {

// The smallest σ a fit may give: a stage whose elites agree in one coordinate would otherwise
// collapse the Gaussian onto a point and give later stages nothing to explore.
constexpr double kMinimumSigma = 1e-3;

bool categorical(const RareEventMarginal& m) { return !m.probabilities.empty(); }

double log_density(const RareEventMarginal& m, double x) {
  if (categorical(m)) return std::log(m.probabilities[static_cast<size_t>(x)]);
  const double u = (x - m.mean) / m.sigma;
  return -0.5 * u * u - std::log(m.sigma) - 0.5 * std::log(2.0 * std::numbers::pi);
}

double draw(const RareEventMarginal& m, RandomStream& stream) {
  if (!categorical(m)) return stream.normal(m.mean, m.sigma);
  double u = stream.uniform(0.0, 1.0);
  for (size_t c = 0; c + 1 < m.probabilities.size(); ++c) {
    if (u < m.probabilities[c]) return static_cast<double>(c);
    u -= m.probabilities[c];
  }
  return static_cast<double>(m.probabilities.size() - 1);
}

using Density = std::vector<RareEventMarginal>;  // independent inputs

// α f + (1 − α) g: what a stage samples from.
struct DefensiveMixture {
  Density nominal;
  Density fitted;
  double nominal_share;

  std::vector<double> draw_point(RandomStream& stream) const {
    const Density& component = stream.uniform(0.0, 1.0) < nominal_share ? nominal : fitted;
    std::vector<double> x(component.size());
    for (size_t k = 0; k < x.size(); ++k) x[k] = draw(component[k], stream);
    return x;
  }
  // f(x) / q(x) = 1 / (α + (1 − α) g(x)/f(x)), from logarithms so tails far out do not overflow.
  double likelihood_ratio(const std::vector<double>& x) const {
    double log_g_over_f = 0.0;
    for (size_t k = 0; k < x.size(); ++k)
      log_g_over_f += log_density(fitted[k], x[k]) - log_density(nominal[k], x[k]);
    return 1.0 / (nominal_share + (1.0 - nominal_share) * std::exp(log_g_over_f));
  }
};

struct Stage {
  std::vector<std::vector<double>> points;
  std::vector<double> scores;
  std::vector<double> weights;
};

Stage run_stage(const DefensiveMixture& q, uint64_t samples, uint64_t stage_index,
                const BatchScore& score, const RareEventOptions& options, uint64_t first) {
  RandomStream stream(options.seed, stage_index, RandomPurpose::rare_event);
  Stage stage;
  stage.points.reserve(samples);
  for (uint64_t i = 0; i < samples; ++i) stage.points.push_back(q.draw_point(stream));
  stage.scores = score(stage.points, first);
  if (stage.scores.size() != samples)
    throw std::logic_error("rare-event score: expected one score per sample");
  for (size_t i = 0; i < samples; ++i) {
    if (std::isnan(stage.scores[i]))
      throw std::runtime_error("rare-event estimate: sample " + std::to_string(first + i) +
                               " scored NaN");
    stage.weights.push_back(q.likelihood_ratio(stage.points[i]));
  }
  return stage;
}

// The stage's elite samples and the weight each has in the fit. Below a level above 0 they are
// the ⌈ρN⌉ lowest scores (ties by sample order, so a margin many samples share still ranks the
// others first), each of weight 1: these stages only have to steer toward the failures, and a
// likelihood-ratio weight would let a mechanism that is common under the nominal but never fails
// (noise thinning a margin) outweigh a rare one that does (a fault). At level 0 they are the
// samples scoring <= 0, weighted by f/q, so the fit approaches the failure region under the
// nominal, the density the final estimate wants.
struct Elites {
  double level = 0.0;  // the ρ quantile of the scores, at least 0
  std::vector<double> weight;
};

Elites elites(const Stage& stage, double elite_share) {
  const std::vector<double>& scores = stage.scores;
  std::vector<size_t> order(scores.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return scores[a] < scores[b]; });
  const size_t count =
      static_cast<size_t>(std::ceil(elite_share * static_cast<double>(scores.size())));
  Elites e{std::max(0.0, scores[order[count - 1]]), std::vector<double>(scores.size(), 0.0)};
  if (e.level == 0.0)
    for (size_t i = 0; i < scores.size(); ++i)
      e.weight[i] = scores[i] <= 0.0 ? stage.weights[i] : 0.0;
  else
    for (size_t i = 0; i < count; ++i) e.weight[order[i]] = 1.0;
  return e;
}

// The weighted maximum-likelihood fit of input k to the elite samples.
RareEventMarginal fit(const Stage& stage, const Elites& elite, size_t k,
                      const RareEventMarginal& shape, double sigma_inflation) {
  RareEventMarginal m;
  double total = 0.0;
  if (categorical(shape)) m.probabilities.assign(shape.probabilities.size(), 0.0);
  for (size_t i = 0; i < stage.points.size(); ++i) {
    const double w = elite.weight[i], x = stage.points[i][k];
    total += w;
    if (categorical(m))
      m.probabilities[static_cast<size_t>(x)] += w;
    else
      m.mean += w * x;
  }
  if (categorical(m)) {
    for (double& p : m.probabilities) p /= total;
    return m;
  }
  m.mean /= total;
  double squares = 0.0;
  for (size_t i = 0; i < stage.points.size(); ++i) {
    const double deviation = stage.points[i][k] - m.mean;
    squares += elite.weight[i] * deviation * deviation;
  }
  m.sigma = sigma_inflation * std::max(kMinimumSigma, std::sqrt(squares / total));
  return m;
}

void smooth(RareEventMarginal& old, const RareEventMarginal& fitted, double beta, double floor) {
  old.mean = beta * fitted.mean + (1.0 - beta) * old.mean;
  old.sigma = beta * fitted.sigma + (1.0 - beta) * old.sigma;
  double total = 0.0;
  for (size_t c = 0; c < old.probabilities.size(); ++c) {
    old.probabilities[c] =
        std::max(floor, beta * fitted.probabilities[c] + (1.0 - beta) * old.probabilities[c]);
    total += old.probabilities[c];
  }
  for (double& p : old.probabilities) p /= total;
}

// Where the fitting starts: every category equally likely (a fault the campaign draws once in a
// thousand runs is drawn in half the first stage's), the continuous inputs as nominal.
Density initial_density(Density d) {
  for (RareEventMarginal& m : d)
    std::fill(m.probabilities.begin(), m.probabilities.end(), 1.0 / m.probabilities.size());
  return d;
}

Density nominal_density(const std::vector<RareEventInput>& inputs) {
  if (inputs.empty())
    throw std::invalid_argument("rare-event estimate: nothing to steer (no random input)");
  Density f;
  for (const RareEventInput& input : inputs) {
    RareEventMarginal m;
    m.probabilities = input.categories;
    double sum = 0.0;
    for (double p : input.categories) {
      if (!(p > 0.0))
        throw std::invalid_argument("rare-event input '" + input.name +
                                    "': category probabilities must be positive");
      sum += p;
    }
    if (!input.categories.empty() && std::abs(sum - 1.0) > 1e-9)
      throw std::invalid_argument("rare-event input '" + input.name +
                                  "': category probabilities must sum to 1");
    f.push_back(std::move(m));
  }
  return f;
}

void check(const RareEventOptions& o) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("rare-event options: " + what);
  };
  require(o.samples_per_stage >= 10, "samples_per_stage must be at least 10");
  require(o.elite_share > 0.0 && o.elite_share < 1.0, "elite_share must be in (0, 1)");
  require(o.elite_share * static_cast<double>(o.samples_per_stage) >= 2.0,
          "elite_share · samples_per_stage must be at least 2 (a fit needs two elites)");
  require(o.smoothing > 0.0 && o.smoothing <= 1.0, "smoothing must be in (0, 1]");
  require(o.defensive_share > 0.0 && o.defensive_share < 1.0, "defensive_share must be in (0, 1)");
  require(o.sigma_inflation >= 1.0, "sigma_inflation must be at least 1");
  require(o.category_floor >= 0.0 && o.category_floor <= 0.5, "category_floor must be in [0, 0.5]");
  require(o.final_samples >= 2, "final_samples must be at least 2");
  require(o.confidence > 0.0 && o.confidence < 1.0, "confidence must be in (0, 1)");
}

}  // namespace

const ConfigSchema<RareEventOptions>& rare_event_options_schema() {
  using O = RareEventOptions;
  static const ConfigSchema<O> schema{
      field("samples_per_stage", &O::samples_per_stage, Presence::kOptional, {10, 1e9}),
      field("elite_share", &O::elite_share, Presence::kOptional, {1e-6, 0.5}),
      field("smoothing", &O::smoothing, Presence::kOptional, {1e-3, 1.0}),
      field("defensive_share", &O::defensive_share, Presence::kOptional, {1e-6, 0.999}),
      field("sigma_inflation", &O::sigma_inflation, Presence::kOptional, {1.0, 10.0}),
      field("category_floor", &O::category_floor, Presence::kOptional, {0.0, 0.5}),
      field("max_stages", &O::max_stages, Presence::kOptional, {1, 1000}),
      field("final_samples", &O::final_samples, Presence::kOptional, {2, 1e9}),
      field("confidence", &O::confidence, Presence::kOptional, {0.5, 0.999999}),
  };
  return schema;
}

RareEventSummary estimate_rare_event_probability(const std::vector<RareEventInput>& inputs,
                                                 const BatchScore& score,
                                                 const RareEventOptions& options,
                                                 const RareEventProgress& progress) {
  check(options);
  const Density nominal = nominal_density(inputs);
  DefensiveMixture q{nominal, initial_density(nominal), options.defensive_share};
  RareEventSummary summary;
  for (uint64_t s = 0; s < options.max_stages && !summary.reached_failures; ++s) {
    const Stage stage =
        run_stage(q, options.samples_per_stage, s, score, options, summary.simulations);
    summary.simulations += options.samples_per_stage;
    const Elites elite = elites(stage, options.elite_share);
    const double level = elite.level;
    if (std::isinf(level))
      throw std::runtime_error(
          "rare-event estimate: stage " + std::to_string(s) +
          " has no finite robustness among its lowest elite_share of samples; the property holds "
          "without a margin to steer toward");
    for (size_t k = 0; k < inputs.size(); ++k)
      smooth(q.fitted[k], fit(stage, elite, k, nominal[k], options.sigma_inflation),
             options.smoothing, options.category_floor);
    RareEventStage record;
    record.level = level;
    record.samples = options.samples_per_stage;
    record.failures = static_cast<uint64_t>(
        std::count_if(stage.scores.begin(), stage.scores.end(), [](double r) { return r < 0.0; }));
    record.density = q.fitted;
    if (progress) progress(record, summary.simulations);
    summary.stages.push_back(std::move(record));
    summary.reached_failures = level == 0.0;
  }

  const Stage final_stage =
      run_stage(q, options.final_samples, options.max_stages, score, options, summary.simulations);
  summary.simulations += options.final_samples;
  summary.final_samples = options.final_samples;
  RunningMean estimate;
  double weight_sum = 0.0, weight_squares = 0.0;
  for (size_t i = 0; i < final_stage.scores.size(); ++i) {
    const bool failed = final_stage.scores[i] < 0.0;
    const double w = failed ? final_stage.weights[i] : 0.0;
    estimate.add(w);
    summary.final_failures += failed ? 1 : 0;
    weight_sum += w;
    weight_squares += w * w;
  }
  const MeanInterval interval = estimate.interval(options.confidence);
  summary.probability = interval.mean;
  summary.lower = std::max(0.0, interval.lower);
  summary.upper = std::min(1.0, interval.upper);
  summary.effective_sample_size =
      weight_squares > 0.0 ? weight_sum * weight_sum / weight_squares : 0.0;
  const double half_width = 0.5 * (interval.upper - interval.lower);
  if (summary.probability > 0.0) {
    summary.relative_half_width = half_width / summary.probability;
    const double z = normal_quantile(options.confidence);
    summary.plain_monte_carlo_simulations =
        z * z * (1.0 - summary.probability) /
        (summary.probability * summary.relative_half_width * summary.relative_half_width);
  } else {
    summary.relative_half_width = std::numeric_limits<double>::infinity();
  }
  return summary;
}

}  // namespace handover
