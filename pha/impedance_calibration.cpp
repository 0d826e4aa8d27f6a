#include "pha/impedance_calibration.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "pha/discretisation.hpp"
#include "pha/impedance_dynamics.hpp"

namespace handover {
namespace {

struct Segment {
  size_t first = 0;
  size_t last = 0;    // inclusive
  bool held = false;  // mode WAM2 (else empty)
};

// θ = [m2 (if fitted), K_P2 (3), K_D2 (3), b (3), then x0, v0 (6) per segment].
class Parameterisation {
 public:
  Parameterisation(bool mass_fitted, double held_mass_kg)
      : mass_fitted_(mass_fitted), held_mass_kg_(held_mass_kg) {}
  int physical() const { return mass_fitted_ ? 10 : 9; }
  Eigen::VectorXd pack(const ImpedanceEstimate& e) const {
    Eigen::VectorXd theta(physical());
    int i = 0;
    if (mass_fitted_) theta[i++] = e.wam2_mass_kg;
    theta.segment<3>(i) = e.stiffness_N_per_m;
    theta.segment<3>(i + 3) = e.damping_N_s_per_m;
    theta.segment<3>(i + 6) = e.bias_force_N;
    return theta;
  }
  ImpedanceEstimate unpack(const Eigen::VectorXd& theta) const {
    ImpedanceEstimate e;
    int i = 0;
    e.wam2_mass_kg = mass_fitted_ ? theta[i++] : held_mass_kg_;
    e.stiffness_N_per_m = theta.segment<3>(i);
    e.damping_N_s_per_m = theta.segment<3>(i + 3);
    e.bias_force_N = theta.segment<3>(i + 6);
    return e;
  }

 private:
  bool mass_fitted_;
  double held_mass_kg_;  // m2 when it is not fitted
};

std::vector<Segment> find_segments(const Trace& trace,
                                   const std::vector<std::optional<GraspMode>>& modes,
                                   double minimum_s) {
  std::vector<Segment> segments;
  size_t start = 0;
  for (size_t k = 1; k <= modes.size(); ++k) {
    if (k < modes.size() && modes[k] == modes[start]) continue;
    const bool usable = modes[start] == GraspMode::empty || modes[start] == GraspMode::WAM2;
    if (usable && trace.samples[k - 1].time_s - trace.samples[start].time_s >= minimum_s - 1e-9)
      segments.push_back({start, k - 1, modes[start] == GraspMode::WAM2});
    start = k;
  }
  return segments;
}

Eigen::VectorXd inputs_at(const TraceSample& s) {
  Eigen::VectorXd u(6);
  u << s.setpoint1_m, s.setpoint2_m;
  return u;
}

}  // namespace

CalibrationSummary calibrate_impedance(const Trace& trace,
                                       const std::vector<std::optional<GraspMode>>& modes,
                                       const ImpedanceParameters& initial,
                                       const CalibrationOptions& options) {
  if (modes.size() != trace.samples.size())
    throw std::invalid_argument("one mode per sample is needed");
  if (trace.samples.size() < 3) throw std::invalid_argument("calibration needs at least 3 samples");
  const double step_s = trace.samples[1].time_s - trace.samples[0].time_s;
  for (size_t k = 1; k < trace.samples.size(); ++k)
    if (std::abs(trace.samples[k].time_s - trace.samples[k - 1].time_s - step_s) > 1e-6 * step_s)
      throw std::invalid_argument(
          "calibration needs evenly spaced samples; resample the trace first");
  const std::vector<Segment> segments = find_segments(trace, modes, options.minimum_segment_s);
  if (options.substeps < 1) throw std::invalid_argument("substeps must be at least 1");
  if (segments.empty())
    throw std::invalid_argument("no segment in mode empty or WAM2 lasts " +
                                std::to_string(options.minimum_segment_s) + " s");
  bool any_held = false;
  for (const Segment& s : segments) any_held = any_held || s.held;
  const Parameterisation parameterisation(any_held, initial.wam2_mass_kg);

  Eigen::VectorXd theta(parameterisation.physical() + 6 * segments.size());
  theta.head(parameterisation.physical()) =
      parameterisation.pack({initial.wam2_mass_kg, initial.wam2_stiffness_N_per_m,
                             initial.wam2_damping_N_s_per_m, Eigen::Vector3d::Zero()});
  for (size_t j = 0; j < segments.size(); ++j) {
    const TraceSample& s = trace.samples[segments[j].first];
    theta.segment<6>(parameterisation.physical() + 6 * j) << s.position_m, s.velocity_m_per_s;
  }
  int samples = 0;
  for (const Segment& s : segments) samples += static_cast<int>(s.last - s.first + 1);
  Eigen::VectorXd weights(6);
  weights << Eigen::Vector3d::Constant(1.0 / options.position_sigma_m),
      Eigen::Vector3d::Constant(1.0 / options.velocity_sigma_m_per_s);

  auto residuals = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    Eigen::VectorXd r(6 * samples);
    const ImpedanceEstimate e = parameterisation.unpack(x.head(parameterisation.physical()));
    if (!(e.wam2_mass_kg > 0.0) || !(e.stiffness_N_per_m.minCoeff() > 0.0) ||
        !(e.damping_N_s_per_m.minCoeff() > 0.0))
      return r.setConstant(std::numeric_limits<double>::infinity());
    ImpedanceParameters p = initial;
    p.wam2_mass_kg = e.wam2_mass_kg;
    p.wam2_stiffness_N_per_m = e.stiffness_N_per_m;
    p.wam2_damping_N_s_per_m = e.damping_N_s_per_m;
    const std::vector<ModeDynamics> dynamics =
        impedance_mode_dynamics(p, options.object_mass_kg, e.bias_force_N);
    const Eigen::MatrixXd no_noise = Eigen::MatrixXd::Zero(6, 6);
    const double substep_s = step_s / options.substeps;
    const DiscreteMode empty = discretise_mode(dynamics[0], no_noise, substep_s);
    const DiscreteMode held = discretise_mode(dynamics[1], no_noise, substep_s);
    int row = 0;
    for (size_t j = 0; j < segments.size(); ++j) {
      const DiscreteMode& d = segments[j].held ? held : empty;
      Eigen::VectorXd state = x.segment<6>(parameterisation.physical() + 6 * j);
      for (size_t k = segments[j].first; k <= segments[j].last; ++k) {
        if (k > segments[j].first) {
          // Catmull-Rom through the samples around the step: the set points are smooth curves.
          const size_t last = trace.samples.size() - 1;
          const Eigen::VectorXd before = inputs_at(trace.samples[k >= 2 ? k - 2 : 0]);
          const Eigen::VectorXd from = inputs_at(trace.samples[k - 1]),
                                to = inputs_at(trace.samples[k]);
          const Eigen::VectorXd after = inputs_at(trace.samples[std::min(k + 1, last)]);
          for (int sub = 0; sub < options.substeps; ++sub) {
            const double w = (sub + 0.5) / options.substeps;  // input at the substep's middle
            const Eigen::VectorXd u =
                from + 0.5 * w *
                           ((to - before) + w * ((2.0 * before - 5.0 * from + 4.0 * to - after) +
                                                 w * (3.0 * (from - to) + after - before)));
            state = d.Ad * state + d.Bd * u + d.cd;
          }
        }
        const TraceSample& s = trace.samples[k];
        Eigen::VectorXd observed(6);
        observed << s.position_m, s.velocity_m_per_s;
        r.segment<6>(6 * row++) = (state - observed).cwiseProduct(weights);
      }
    }
    return r;
  };

  CalibrationSummary summary;
  summary.solver = levenberg_marquardt(residuals, theta, options.solver);
  summary.mass_fitted = any_held;
  summary.segments = static_cast<int>(segments.size());
  summary.samples = samples;
  summary.estimate =
      parameterisation.unpack(summary.solver.parameters.head(parameterisation.physical()));
  summary.standard_error =
      parameterisation.unpack(summary.solver.standard_errors().head(parameterisation.physical()));
  if (!any_held) summary.standard_error.wam2_mass_kg = 0.0;
  return summary;
}

std::string CalibrationSummary::BriefReport() const {
  std::ostringstream text;
  text.precision(4);
  auto axes = [&](const Eigen::Vector3d& value, const Eigen::Vector3d& error) {
    std::ostringstream out;
    out.precision(4);
    for (int i = 0; i < 3; ++i) out << (i ? ", " : "") << value[i] << " ± " << error[i];
    return out.str();
  };
  text << "Calibrated on " << segments << " mode segments (" << samples << " samples). "
       << solver.BriefReport() << "\n  m2    = " << estimate.wam2_mass_kg;
  if (mass_fitted)
    text << " ± " << standard_error.wam2_mass_kg << " kg\n";
  else
    text << " kg (held: no WAM2 segment, so the mass scale is not identifiable)\n";
  text << "  K_P2  = " << axes(estimate.stiffness_N_per_m, standard_error.stiffness_N_per_m)
       << " N/m\n"
       << "  K_D2  = " << axes(estimate.damping_N_s_per_m, standard_error.damping_N_s_per_m)
       << " N s/m\n"
       << "  bias  = " << axes(estimate.bias_force_N, standard_error.bias_force_N) << " N";
  return text.str();
}

void write_calibrated_model(const std::string& input_model_path, const ImpedanceEstimate& e,
                            const std::string& output_path) {
  YAML::Node root = YAML::LoadFile(input_model_path);
  YAML::Node dynamics = root["dynamics"];
  if (!dynamics || dynamics["type"].as<std::string>("") != "impedance" || !dynamics["impedance"])
    throw std::invalid_argument(input_model_path + ": calibration writes impedance models only");
  auto sequence = [](const Eigen::Vector3d& v) {
    YAML::Node node(YAML::NodeType::Sequence);
    for (int i = 0; i < 3; ++i) node.push_back(v[i]);
    node.SetStyle(YAML::EmitterStyle::Flow);
    return node;
  };
  YAML::Node impedance = dynamics["impedance"];
  impedance["wam2_mass_kg"] = e.wam2_mass_kg;
  impedance["wam2_stiffness_N_per_m"] = sequence(e.stiffness_N_per_m);
  impedance["wam2_damping_N_s_per_m"] = sequence(e.damping_N_s_per_m);
  dynamics["bias_force_N"] = sequence(e.bias_force_N);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  AtomicFile file(output_path);
  file.stream() << "# Calibrated by handover calibrate from " << input_model_path << ".\n"
                << out.c_str() << '\n';
  file.commit();
}

}  // namespace handover
