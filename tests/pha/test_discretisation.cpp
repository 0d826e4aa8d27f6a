#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include "pha/discretisation.hpp"
#include "plants/cvode_integrator.hpp"

namespace handover {
namespace {

const std::string kModelFile = std::string(HANDOVER_CONFIG_DIR) + "/pha_model.yaml";

// ẋ = A x + B u + c with u constant, integrated by CVODE: an independent check of exp().
class LinearOde final : public OdeSystem {
 public:
  LinearOde(const ModeDynamics& d, Eigen::VectorXd u) : d_(d), u_(std::move(u)) {}
  void derivative(double, const double* y, double* dy) const override {
    Eigen::Map<Eigen::VectorXd>(dy, d_.A.rows()) =
        d_.A * Eigen::Map<const Eigen::VectorXd>(y, d_.A.rows()) + d_.B * u_ + d_.c;
  }

 private:
  const ModeDynamics& d_;
  Eigen::VectorXd u_;
};

TEST(Discretisation, OneStepEqualsCvodeIntegration) {
  const PhaModel model = PhaModel::load(kModelFile, 2.05);
  Eigen::VectorXd x0(6), u(6);
  x0 << 0.5, -0.1, 0.4, 0.2, -0.3, 0.1;
  u << 0.52, 0.01, 0.43, 0.49, -0.02, 0.38;
  IntegratorOptions tight;
  tight.relative_tolerance = 1e-13;
  tight.absolute_tolerance = 1e-15;
  for (size_t mode = 0; mode < model.dynamics.size(); ++mode) {
    const ModeDynamics& dynamics = model.dynamics[mode];
    const DiscreteMode d =
        discretise_mode(dynamics, model.process_noise_density[mode], model.step_s);
    LinearOde ode(dynamics, u);
    CvodeIntegrator integrator(ode, 6, tight);
    integrator.reset(0.0, x0);
    integrator.advance_to(model.step_s);
    const Eigen::VectorXd discrete = d.Ad * x0 + d.Bd * u + d.cd;
    EXPECT_LE((discrete - integrator.state()).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Discretisation, VanLoanEqualsQuadratureOfTheNoiseIntegral) {
  const PhaModel model = PhaModel::load(kModelFile, 2.05);
  for (size_t mode = 0; mode < model.dynamics.size(); ++mode) {
    const ModeDynamics& dynamics = model.dynamics[mode];
    const Eigen::MatrixXd& noise = model.process_noise_density[mode];
    const DiscreteMode d = discretise_mode(dynamics, noise, model.step_s);
    // Qd = ∫₀^Δt e^{Aτ} Q_c e^{Aᵀτ} dτ by composite Simpson with 2000 intervals.
    const int intervals = 2000;
    const double h = model.step_s / intervals;
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(6, 6);
    for (int i = 0; i <= intervals; ++i) {
      const Eigen::MatrixXd e = (dynamics.A * (i * h)).exp();
      const double weight = (i == 0 || i == intervals) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      sum += weight * e * noise * e.transpose();
    }
    const Eigen::MatrixXd quadrature = sum * h / 3.0;
    EXPECT_LE((quadrature - d.Qd).cwiseAbs().maxCoeff(), 1e-12 * quadrature.norm() + 1e-16);
    EXPECT_GT(d.Qd.norm(), 0.0);
  }
}

TEST(Discretisation, FindsOneIndependentBlockPerAxis) {
  const DiscreteModel discrete = discretise(PhaModel::load(kModelFile, 2.05));
  ASSERT_EQ(discrete.blocks.size(), 3u);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_EQ(discrete.blocks[axis].states, (std::vector<int>{axis, axis + 3}));
    EXPECT_EQ(discrete.blocks[axis].observations, (std::vector<int>{axis, axis + 3}));
  }
}

}  // namespace
}  // namespace handover
