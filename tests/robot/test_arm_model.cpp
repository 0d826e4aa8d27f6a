#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <array>
#include <kdl/frames.hpp>
#include <numbers>
#include <vector>

#include "core/random.hpp"
#include "robot/arm_model.hpp"
#include "support/kdl_arm.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;
constexpr double kPi = std::numbers::pi;

ArmModel load_arm(const std::string& name) {
  return ArmModel(load_wam4_parameters(kConfigDir + "/arm_" + name + ".yaml"));
}

// docs/wam4.md's link matrix, row by row, independent of KDL.
Eigen::Matrix4d dh_matrix(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d t;
  t << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return t;
}

// docs/wam4.md's table typed in again (not read from the YAML): α, a, d for links 1–4 and the tool.
constexpr std::array<std::array<double, 3>, 5> kDhTable{{{-kPi / 2, 0.0, 0.0},
                                                         {kPi / 2, 0.0, 0.0},
                                                         {-kPi / 2, 0.045, 0.550},
                                                         {kPi / 2, -0.045, 0.0},
                                                         {0.0, 0.0, 0.36}}};

// World frames of links 1–4 and the tool plate, by the DH product written out.
std::array<Eigen::Matrix4d, 5> frames_by_hand(const Eigen::Matrix4d& base, const JointVector& q) {
  std::array<Eigen::Matrix4d, 5> frames;
  Eigen::Matrix4d product = base;
  for (int i = 0; i < 5; ++i) {
    const auto& [alpha, a, d] = kDhTable[i];
    product = product * dh_matrix(i < 4 ? q(i) : 0.0, d, a, alpha);
    frames[i] = product;
  }
  return frames;
}

Eigen::Vector3d tool_by_hand(const ArmModel& model, const JointVector& q) {
  return frames_by_hand(model.parameters().base_in_world.matrix(), q)[4].topRightCorner<3, 1>();
}

// The bodies riding on each frame of frames_by_hand: links 1–4, then the payload.
std::array<MassProperties, 5> bodies(const Wam4Parameters& parameters) {
  return {parameters.joints[0].link, parameters.joints[1].link, parameters.joints[2].link,
          parameters.joints[3].link, parameters.payload};
}

// V(q) = Σ m_i g z_i over every centre of mass.
double potential_energy_J(const ArmModel& model, const JointVector& q) {
  const auto frames = frames_by_hand(model.parameters().base_in_world.matrix(), q);
  const auto masses = bodies(model.parameters());
  double energy = 0.0;
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d center = (frames[i] * masses[i].center_of_mass_m.homogeneous()).head<3>();
    energy += masses[i].mass_kg * model.parameters().gravity_m_per_s2 * center.z();
  }
  return energy;
}

// T = Σ ½ m |v_c|² + ½ ωᵀ I ω, velocities by central differences of the hand-made frames.
double kinetic_energy_by_hand_J(const ArmModel& model, const JointVector& q,
                                const JointVector& rates) {
  const double step_s = 1e-6;
  const Eigen::Matrix4d base = model.parameters().base_in_world.matrix();
  const auto ahead = frames_by_hand(base, q + step_s * rates);
  const auto behind = frames_by_hand(base, q - step_s * rates);
  const auto now = frames_by_hand(base, q);
  const auto masses = bodies(model.parameters());
  double energy = 0.0;
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector4d center = masses[i].center_of_mass_m.homogeneous();
    const Eigen::Vector3d velocity = ((ahead[i] - behind[i]) * center).head<3>() / (2 * step_s);
    const Eigen::Matrix3d rotation = now[i].topLeftCorner<3, 3>();
    const Eigen::Matrix3d spin =
        (ahead[i] - behind[i]).topLeftCorner<3, 3>() / (2 * step_s) * rotation.transpose();
    const Eigen::Vector3d omega(spin(2, 1), spin(0, 2), spin(1, 0));
    const Eigen::Matrix3d inertia_world =
        rotation * masses[i].inertia_about_center_of_mass_kg_m2 * rotation.transpose();
    energy +=
        0.5 * masses[i].mass_kg * velocity.squaredNorm() + 0.5 * omega.dot(inertia_world * omega);
  }
  return energy;
}

const std::vector<JointVector> kPoses = {
    JointVector(0.0, 0.0, 0.0, 0.0),   JointVector(0.0, -2.0, 0.0, 3.13),
    JointVector(0.3, 0.8, -0.5, 1.2),  JointVector(-1.1, -0.4, 1.7, 2.2),
    JointVector(2.0, 1.5, -2.5, -0.6), JointVector(0.5, 0.5, 0.5, 0.206)};

TEST(ArmModel, KdlDhIsWam4mdsStandardConvention) {
  for (double theta : {0.0, 0.7, -2.1})
    for (double alpha : {-kPi / 2, kPi / 2, 0.4})
      for (double a : {0.0, 0.045, -0.3})
        for (double d : {0.0, 0.55, -0.2}) {
          const KDL::Frame frame = KDL::Frame::DH(a, alpha, d, theta);
          Eigen::Matrix4d kdl = Eigen::Matrix4d::Identity();
          for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) kdl(r, c) = frame.M(r, c);
            kdl(r, 3) = frame.p(r);
          }
          EXPECT_LT((kdl - dh_matrix(theta, d, a, alpha)).cwiseAbs().maxCoeff(), 1e-15);
        }
}

TEST(ArmModel, ForwardKinematicsMatchesPlainGeometry) {
  const ArmModel wam1 = load_arm("wam1");
  // Zero pose: every joint axis lines up so the arm points straight up; the two 4.5 cm elbow
  // offsets cancel, leaving 0.55 m of upper arm plus 0.36 m of forearm and plate above the base.
  EXPECT_LT((wam1.tool_position_m(JointVector::Zero()) - Eigen::Vector3d(0, 0, 0.91)).norm(),
            1e-12);
  // Shoulder pitched forward by π/2: the same straight arm lies along +x.
  EXPECT_LT(
      (wam1.tool_position_m(JointVector(0, kPi / 2, 0, 0)) - Eigen::Vector3d(0.91, 0, 0)).norm(),
      1e-12);
  // Elbow bent π/2 (forward, about +y) with the upper arm vertical: the elbow sits at
  // (0.045, 0, 0.55); the forearm's −4.5 cm offset now points up and the 0.36 m forearm and
  // plate point along +x: tool at (0.045 + 0.36, 0, 0.55 + 0.045).
  EXPECT_LT((wam1.tool_position_m(JointVector(0, 0, 0, kPi / 2)) - Eigen::Vector3d(0.405, 0, 0.595))
                .norm(),
            1e-12);
  // WAM2 stands at (1, 0, 0) turned half a turn: pitched forward it reaches toward WAM1.
  const ArmModel wam2 = load_arm("wam2");
  EXPECT_LT(
      (wam2.tool_position_m(JointVector(0, kPi / 2, 0, 0)) - Eigen::Vector3d(0.09, 0, 0)).norm(),
      1e-12);
}

TEST(ArmModel, ForwardKinematicsMatchesTheDhProductWrittenOut) {
  for (const std::string name : {"wam1", "wam2"}) {
    const ArmModel model = load_arm(name);
    for (const JointVector& q : kPoses)
      EXPECT_LT((model.tool_position_m(q) - tool_by_hand(model, q)).norm(), 1e-12)
          << name << " at q = " << q.transpose();
  }
  // Home (0, −2, 0, 3.13), folded. With q1 = q3 = 0 the arm stays in the x–z plane, both
  // pitch axes along y: the upper arm (0.55 m along its axis, 0.045 m offset across it) is
  // pitched by q2, the forearm (−0.045 m across, 0.36 m along) by q2 + q4, so it folds back
  // up along the upper arm and the tool ends 0.21 m behind the shoulder, level with it.
  const ArmModel wam1 = load_arm("wam1");
  const Eigen::Vector3d home = wam1.tool_position_m(JointVector(0, -2, 0, 3.13));
  const Eigen::Vector3d upper_arm = 0.55 * Eigen::Vector3d(std::sin(-2.0), 0, std::cos(-2.0)) +
                                    0.045 * Eigen::Vector3d(std::cos(-2.0), 0, -std::sin(-2.0));
  const double forearm_pitch = -2.0 + 3.13;
  const Eigen::Vector3d forearm =
      -0.045 * Eigen::Vector3d(std::cos(forearm_pitch), 0, -std::sin(forearm_pitch)) +
      0.36 * Eigen::Vector3d(std::sin(forearm_pitch), 0, std::cos(forearm_pitch));
  EXPECT_LT((home - (upper_arm + forearm)).norm(), 1e-12) << home.transpose();
  EXPECT_LT((home - Eigen::Vector3d(-0.2124, 0, 0.0063)).norm(), 1e-4);
}

TEST(ArmModel, JacobianMatchesFiniteDifferencesOfForwardKinematics) {
  const ArmModel model = load_arm("wam2");
  const double step_rad = 1e-6;
  for (const JointVector& q : kPoses) {
    PositionJacobian numeric;
    for (int j = 0; j < kArmJointCount; ++j) {
      const JointVector dq = step_rad * JointVector::Unit(j);
      numeric.col(j) =
          (model.tool_position_m(q + dq) - model.tool_position_m(q - dq)) / (2 * step_rad);
    }
    EXPECT_LT((model.position_jacobian(q) - numeric).cwiseAbs().maxCoeff(), 1e-8)
        << "q = " << q.transpose();
  }
}

TEST(ArmModel, MassMatrixIsSymmetricPositiveDefinite) {
  const ArmModel model = load_arm("wam1");
  for (const JointVector& q : kPoses) {
    const MassMatrix mass = model.mass_matrix(q);
    EXPECT_LT((mass - mass.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(Eigen::LLT<MassMatrix>(mass).info(), Eigen::Success) << "q = " << q.transpose();
  }
}

TEST(ArmModel, KineticEnergyMatchesTheBodiesMovingOnTheDhFrames) {
  const ArmModel model = load_arm("wam2");
  const JointVector rates(0.7, -0.4, 1.1, 0.9);
  for (const JointVector& q : kPoses) {
    const double by_hand = kinetic_energy_by_hand_J(model, q, rates);
    EXPECT_NEAR(0.5 * rates.dot(model.mass_matrix(q) * rates), by_hand, 1e-7 * by_hand)
        << "q = " << q.transpose();
  }
}

TEST(ArmModel, GravityTorquesAreTheGradientOfPotentialEnergy) {
  // g(q) holds the arm against gravity: g = +∂V/∂q (the generalised gravity force is −∂V/∂q).
  for (const std::string name : {"wam1", "wam2"}) {
    const ArmModel model = load_arm(name);
    const double step_rad = 1e-6;
    for (const JointVector& q : kPoses) {
      JointVector gradient;
      for (int j = 0; j < kArmJointCount; ++j) {
        const JointVector dq = step_rad * JointVector::Unit(j);
        gradient(j) = (potential_energy_J(model, q + dq) - potential_energy_J(model, q - dq)) /
                      (2 * step_rad);
      }
      EXPECT_LT((model.gravity_torques(q) - gradient).cwiseAbs().maxCoeff(), 1e-7)
          << name << " at q = " << q.transpose();
    }
  }
}

TEST(ArmModel, CoriolisTorquesFollowFromTheMassMatrix) {
  // Lagrange: C(q, q̇) q̇ = Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q, which also gives q̇ᵀ(Ṁ − 2C) q̇ = 0.
  const ArmModel model = load_arm("wam1");
  const JointVector rates(0.7, -0.4, 1.1, 0.9);
  const double step = 1e-6;
  for (const JointVector& q : kPoses) {
    const MassMatrix mass_rate =
        (model.mass_matrix(q + step * rates) - model.mass_matrix(q - step * rates)) / (2 * step);
    JointVector kinetic_gradient;
    for (int j = 0; j < kArmJointCount; ++j) {
      const JointVector dq = step * JointVector::Unit(j);
      kinetic_gradient(j) = 0.5 *
                            (rates.dot(model.mass_matrix(q + dq) * rates) -
                             rates.dot(model.mass_matrix(q - dq) * rates)) /
                            (2 * step);
    }
    const JointTorques coriolis = model.coriolis_torques(q, rates);
    EXPECT_LT((coriolis - (mass_rate * rates - kinetic_gradient)).cwiseAbs().maxCoeff(), 1e-7)
        << "q = " << q.transpose();
    EXPECT_NEAR(rates.dot(mass_rate * rates), 2 * rates.dot(coriolis), 1e-7);
  }
}

TEST(ArmModel, BiasTorquesAreCoriolisPlusGravity) {
  const ArmModel model = load_arm("wam1");
  const JointVector rates(0.7, -0.4, 1.1, 0.9);
  for (const JointVector& q : kPoses)
    EXPECT_LT((model.bias_torques(q, rates) -
               (model.coriolis_torques(q, rates) + model.gravity_torques(q)))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-10)
        << "q = " << q.transpose();
}

TEST(ArmModel, UnforcedArmConservesEnergy) {
  const ArmModel model = load_arm("wam1");
  using State = Eigen::Matrix<double, 8, 1>;
  auto derivative = [&](const State& state) {
    const JointVector q = state.head<4>(), rates = state.tail<4>();
    State result;
    result << rates, model.mass_matrix(q).ldlt().solve(-model.coriolis_torques(q, rates) -
                                                       model.gravity_torques(q));
    return result;
  };
  auto energy_J = [&](const State& state) {
    const JointVector q = state.head<4>(), rates = state.tail<4>();
    return 0.5 * rates.dot(model.mass_matrix(q) * rates) + potential_energy_J(model, q);
  };
  State state;
  state << 0.3, 0.8, -0.5, 1.2, 0.5, -0.3, 0.8, 0.4;
  const double start_J = energy_J(state);
  const double step_s = 2.5e-4;
  for (int k = 0; k < 4000; ++k) {  // 1 s with classical RK4
    const State k1 = derivative(state);
    const State k2 = derivative(state + 0.5 * step_s * k1);
    const State k3 = derivative(state + 0.5 * step_s * k2);
    const State k4 = derivative(state + step_s * k3);
    state += step_s / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_GT(state.tail<4>().norm(), 1.0);  // it really swung
  EXPECT_LT(std::abs(energy_J(state) - start_J), 1e-6 * std::abs(start_J))
      << "start " << start_J << " J, end " << energy_J(state) << " J";
}

double largest_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// The arms as configured, their controllers' mass-scaled models, one without a payload, and one
// with a twisted tool plate and an off-axis payload (exercising the payload's merge into link 4).
std::vector<Wam4Parameters> reference_arms() {
  const Wam4Parameters wam1 = load_wam4_parameters(kConfigDir + "/arm_wam1.yaml");
  const Wam4Parameters wam2 = load_wam4_parameters(kConfigDir + "/arm_wam2.yaml");
  Wam4Parameters bare = wam2;
  bare.payload = MassProperties{};
  Wam4Parameters twisted = wam1;
  twisted.tool = DhRow{0.7, 0.03, 0.36};
  twisted.payload.center_of_mass_m = Eigen::Vector3d(0.02, -0.05, 0.08);
  twisted.payload.inertia_about_center_of_mass_kg_m2(0, 1) = 0.0003;
  twisted.payload.inertia_about_center_of_mass_kg_m2(1, 0) = 0.0003;
  return {wam1, wam2, with_scaled_masses(wam1, 1.03), bare, twisted};
}

TEST(ArmModel, MatchesOrocosKdlToRoundOff) {
  RandomStream random(2026, 0, RandomPurpose::plant_parameters);
  for (const Wam4Parameters& parameters : reference_arms()) {
    const ArmModel model(parameters);
    testing::KdlArm kdl(parameters);
    std::vector<JointVector> poses = kPoses;
    for (int k = 0; k < 20; ++k) {
      JointVector q;
      for (int j = 0; j < kArmJointCount; ++j)
        q(j) = random.uniform(parameters.joints[j].lower_limit_rad,
                              parameters.joints[j].upper_limit_rad);
      poses.push_back(q);
    }
    for (const JointVector& q : poses) {
      JointVector rates;
      for (int j = 0; j < kArmJointCount; ++j) rates(j) = random.uniform(-2.0, 2.0);
      const Eigen::Isometry3d tool = kdl.tool_pose(q);
      const ArmDynamicsTerms terms = model.dynamics(q, rates);
      const std::string where = parameters.name + " at q = " + std::to_string(q(0)) + ", " +
                                std::to_string(q(1)) + ", " + std::to_string(q(2)) + ", " +
                                std::to_string(q(3));
      EXPECT_LT(largest_difference(model.tool_position_m(q), tool.translation()), 1e-12) << where;
      EXPECT_LT(largest_difference(model.tool_orientation(q).toRotationMatrix(), tool.linear()),
                1e-12)
          << where;
      EXPECT_LT(largest_difference(model.position_jacobian(q), kdl.position_jacobian(q)), 1e-12)
          << where;
      EXPECT_LT(largest_difference(model.mass_matrix(q), kdl.mass_matrix(q)), 1e-10) << where;
      EXPECT_LT(
          largest_difference(model.coriolis_torques(q, rates), kdl.coriolis_torques(q, rates)),
          1e-10)
          << where;
      EXPECT_LT(largest_difference(model.gravity_torques(q), kdl.gravity_torques(q)), 1e-10)
          << where;
      EXPECT_LT(largest_difference(model.bias_torques(q, rates), kdl.bias_torques(q, rates)), 1e-10)
          << where;
      // The one-pass terms are the same numbers as the separate queries.
      EXPECT_EQ(terms.tool_position_m, model.tool_position_m(q)) << where;
      EXPECT_EQ(terms.position_jacobian, model.position_jacobian(q)) << where;
      EXPECT_EQ(terms.mass_matrix, model.mass_matrix(q)) << where;
      EXPECT_EQ(terms.bias_torques_N_m, model.bias_torques(q, rates)) << where;
      const ArmStatics statics = model.statics(q);
      EXPECT_EQ(statics.tool_position_m, model.tool_position_m(q)) << where;
      EXPECT_EQ(statics.position_jacobian, model.position_jacobian(q)) << where;
      EXPECT_EQ(statics.gravity_torques_N_m, model.gravity_torques(q)) << where;
    }
  }
}

TEST(ArmModel, CopiesComputeIndependently) {
  const ArmModel original = load_arm("wam1");
  ArmModel copy = original;
  const JointVector q(0.3, 0.8, -0.5, 1.2);
  EXPECT_EQ(copy.mass_matrix(q), original.mass_matrix(q));
  copy = load_arm("wam2");
  EXPECT_NE(copy.tool_position_m(q), original.tool_position_m(q));
}

}  // namespace
}  // namespace handover
