#include <gtest/gtest.h>

#include <cmath>

#include "plants/cvode_integrator.hpp"

namespace handover {
namespace {

// ẏ = −λ y with an analytic Jacobian, and the harmonic oscillator without one.
class Decay final : public OdeSystem {
 public:
  void derivative(double, const double* y, double* dy) const override { dy[0] = -2.0 * y[0]; }
  bool jacobian(double, const double*, double* j) const override {
    j[0] = -2.0;
    return true;
  }
};

class Oscillator final : public OdeSystem {
 public:
  void derivative(double, const double* y, double* dy) const override {
    dy[0] = y[1];
    dy[1] = -y[0];
  }
};

IntegratorOptions tight(IntegratorOptions::Method method) {
  IntegratorOptions options;
  options.method = method;
  options.relative_tolerance = 1e-12;
  options.absolute_tolerance = 1e-14;
  return options;
}

TEST(CvodeIntegrator, MatchesExponentialDecayAndStopsExactly) {
  Decay system;
  CvodeIntegrator integrator(system, 1, tight(IntegratorOptions::Method::bdf));
  integrator.reset(0.0, Eigen::VectorXd::Constant(1, 1.0));
  for (double t : {0.1, 0.35, 1.0, 2.5}) {
    integrator.advance_to(t);
    EXPECT_EQ(integrator.time_s(), t);
    EXPECT_NEAR(integrator.state()[0], std::exp(-2.0 * t), 1e-9 * std::exp(-2.0 * t));
  }
}

TEST(CvodeIntegrator, AdamsConservesOscillatorEnergy) {
  Oscillator system;
  CvodeIntegrator integrator(system, 2, tight(IntegratorOptions::Method::adams));
  Eigen::VectorXd start(2);
  start << 1.0, 0.0;
  integrator.reset(0.0, start);
  integrator.advance_to(10.0);
  EXPECT_NEAR(integrator.state()[0], std::cos(10.0), 1e-9);
  EXPECT_NEAR(integrator.state()[1], -std::sin(10.0), 1e-9);
}

TEST(CvodeIntegrator, ResetRestartsFromTheGivenState) {
  Decay system;
  CvodeIntegrator integrator(system, 1, tight(IntegratorOptions::Method::bdf));
  integrator.reset(0.0, Eigen::VectorXd::Constant(1, 1.0));
  integrator.advance_to(1.0);
  integrator.reset(1.0, Eigen::VectorXd::Constant(1, 3.0));
  integrator.advance_to(1.5);
  EXPECT_NEAR(integrator.state()[0], 3.0 * std::exp(-1.0), 1e-10);
}

}  // namespace
}  // namespace handover
