#pragma once
// Calibration of WAM2's impedance model from a recording: m2, K_P2, K_D2 per axis and a constant
// bias force per axis, fitted by nonlinear least squares (output error: each segment simulated
// with the exact discretisation of eqs. 4-5 from its own fitted initial state, against the
// observed positions and velocities).
//
// What a recording can tell: in mode empty only K_P2/m2, K_D2/m2 and b/m2 are identifiable (the
// motion is the same if every force and the mass scale together). Segments in mode WAM2 with a
// known object mass fix the scale (the object's weight and inertia are known forces), so m2 is
// fitted only when the trace has WAM2 segments; otherwise it is held at its initial value. A
// constant encoder offset o is indistinguishable from a bias force K_P2·o: b absorbs both.
#include <optional>
#include <string>
#include <vector>

#include "core/impedance_parameters.hpp"
#include "core/levenberg_marquardt.hpp"
#include "core/trace.hpp"

namespace handover {

struct CalibrationOptions {
  double object_mass_kg = 2.05;     // the object WAM2 holds in its WAM2 segments
  double minimum_segment_s = 2.0;   // shorter mode segments are not used
  double position_sigma_m = 0.001;  // residual weights: the encoders' noise
  double velocity_sigma_m_per_s = 0.01;
  // Each step is simulated in this many substeps with the set points interpolated between
  // samples (Catmull-Rom): holding them over a 0.1 s step biases K_D2 by about 8 % under fast
  // moves.
  int substeps = 10;
  LevenbergMarquardtOptions solver;
};

struct ImpedanceEstimate {
  double wam2_mass_kg = 0.0;
  Eigen::Vector3d stiffness_N_per_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d damping_N_s_per_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d bias_force_N = Eigen::Vector3d::Zero();
};

struct CalibrationSummary {
  ImpedanceEstimate estimate;
  ImpedanceEstimate standard_error;  // from the Jacobian at the optimum; mass 0 if held
  bool mass_fitted = false;
  int segments = 0;  // mode segments used
  int samples = 0;
  LevenbergMarquardtSummary solver;

  std::string BriefReport() const;
};

// `modes`: per sample, WAM2's mode (the trace's true mode or an estimator's MAP mode); segments in
// empty and WAM2 are used. Starts from `initial` (its WAM1 values are not used). Throws
// std::invalid_argument when the samples are not evenly spaced or no segment is long enough.
CalibrationSummary calibrate_impedance(const Trace& trace,
                                       const std::vector<std::optional<GraspMode>>& modes,
                                       const ImpedanceParameters& initial,
                                       const CalibrationOptions& options = {});

// The model file `input_model_path` (dynamics.type impedance) with WAM2's mass, stiffness and
// damping and dynamics.bias_force_N replaced by the estimate, written to `output_path`.
void write_calibrated_model(const std::string& input_model_path, const ImpedanceEstimate& estimate,
                            const std::string& output_path);

}  // namespace handover
