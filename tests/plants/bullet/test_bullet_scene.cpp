// The Bullet scene against independent truth: the arm's forward kinematics and joint
// accelerations against orocos-kdl, a free fall against g t²/2, and a two-pad hold against
// the Coulomb holding limit μ · F_grip ≥ m g / 2 computed from the settings (at the shipped
// physics step and solver iterations).
#include <gtest/gtest.h>

#include <cmath>

#include "plants/arm/two_arm_plant_config.hpp"
#include "plants/bullet/bullet_plant_config.hpp"
#include "robot/arm_model.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

Wam4Parameters wam2() { return TwoArmPlantConfig::load(kConfigDir + "/plant_arm.yaml").wam2; }
PhysicsSettings shipped_physics() {
  return BulletPlantConfig::load(kConfigDir + "/plant_bullet.yaml").physics;
}
HandSettings shipped_hand() {
  return BulletPlantConfig::load(kConfigDir + "/plant_bullet.yaml").hand.pads;
}

TEST(BulletScene, ToolPoseMatchesTheDhForwardKinematics) {
  const Wam4Parameters arm = wam2();
  const ArmModel model(arm);
  for (const JointVector& q :
       {JointVector(0.3, -0.4, 0.5, 1.2), JointVector(-1.0, 0.7, -0.3, 2.4)}) {
    BulletScene scene(PhysicsSettings{});
    scene.add_arm(arm, HandSettings{}, q);
    const Eigen::Isometry3d pose = scene.tool_pose(0);
    EXPECT_LT((pose.translation() - model.tool_position_m(q)).norm(), 1e-12);
    EXPECT_LT((pose.linear() - model.tool_orientation(q).toRotationMatrix()).norm(), 1e-12);
  }
}

// The drawn chain: from the base, each DH frame's origin lies √(a² + d²) from the one before
// (Rz(q) Tz(d) Tx(a) moves it d along one axis and a along a perpendicular one), and the last
// point is the tool position of the arm model's forward kinematics.
TEST(BulletScene, ArmChainRunsFromTheBaseThroughTheDhOriginsToTheTool) {
  Wam4Parameters arm = wam2();
  const ArmModel model(arm);
  const JointVector q(0.3, -0.4, 0.5, 1.2);
  BulletScene scene(PhysicsSettings{});
  scene.add_arm(arm, HandSettings{}, q);
  const std::vector<Eigen::Vector3d> chain = scene.chain_m(0);
  ASSERT_EQ(chain.size(), static_cast<size_t>(kArmJointCount + 2));
  EXPECT_LT((chain.front() - arm.base_in_world.translation()).norm(), 1e-12);
  EXPECT_LT((chain.back() - model.tool_position_m(q)).norm(), 1e-12);
  for (int j = 0; j <= kArmJointCount; ++j) {
    const DhRow& row = j < kArmJointCount ? arm.joints[j].dh : arm.tool;
    EXPECT_NEAR((chain[j + 1] - chain[j]).norm(), std::hypot(row.a_m, row.d_m), 1e-12) << j;
  }
}

// The drawn boxes: an open hand's pads centred gap / 2 + half their thickness either side of
// the grasp point along the tool's y; the object and a support where they were put.
TEST(BulletScene, BoxesSitWhereThePadsObjectAndSupportWerePut) {
  const Eigen::Isometry3d tool(Eigen::Translation3d(0.4, 0.1, 0.5) *
                               Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  HandSettings hand;
  hand.grasp_center_in_tool_m = Eigen::Vector3d(0.0, 0.0, 0.06);
  BulletScene scene(PhysicsSettings{});
  scene.add_fixed_hand(tool, hand);
  const Eigen::Isometry3d object_pose(Eigen::Translation3d(0.0, 0.0, 1.0));
  scene.add_object(object_pose, ObjectSettings{});
  const Eigen::Vector3d table_half(0.08, 0.08, 0.2);
  scene.add_support(Eigen::Vector3d(1.0, 0.0, 0.4), table_half, 0.5);
  const std::vector<SceneBox> boxes = scene.boxes();
  ASSERT_EQ(boxes.size(), 4u);
  const double offset = 0.5 * hand.open_gap_m + hand.pad_half_extents_m.y();
  for (int side = 0; side < 2; ++side) {
    const SceneBox& pad = boxes[side];
    EXPECT_EQ(pad.kind, SceneBox::Kind::pad);
    EXPECT_EQ(pad.hand, 0);
    EXPECT_LT((pad.half_extents_m - hand.pad_half_extents_m).norm(), 1e-12);
    const Eigen::Vector3d expected =
        tool *
        (hand.grasp_center_in_tool_m + (side == 0 ? offset : -offset) * Eigen::Vector3d::UnitY());
    EXPECT_LT((pad.pose.translation() - expected).norm(), 1e-12) << side;
    EXPECT_LT((pad.pose.linear() - tool.linear()).norm(), 1e-12) << side;
  }
  EXPECT_EQ(boxes[2].kind, SceneBox::Kind::object);
  EXPECT_LT((boxes[2].half_extents_m - ObjectSettings{}.half_extents_m).norm(), 1e-12);
  EXPECT_LT((boxes[2].pose.matrix() - object_pose.matrix()).norm(), 1e-12);
  EXPECT_EQ(boxes[3].kind, SceneBox::Kind::support);
  EXPECT_LT((boxes[3].half_extents_m - table_half).norm(), 1e-12);
  EXPECT_LT((boxes[3].pose.translation() - Eigen::Vector3d(1.0, 0.0, 0.2)).norm(), 1e-12);
}

// From rest with no torque and no friction, the first step's q̇ / Δt is M(q)⁻¹ (−g(q)).
TEST(BulletScene, JointAccelerationsMatchTheRigidBodyModel) {
  Wam4Parameters arm = wam2();
  for (ArmJoint& joint : arm.joints)
    joint.viscous_friction_N_m_s_per_rad = joint.coulomb_friction_N_m = 0.0;
  HandSettings hand;
  hand.pad_mass_kg = 1e-6;  // the pads' mass is not in the model's payload
  const JointVector q(0.2, 0.5, -0.4, 1.6);
  PhysicsSettings physics;
  physics.time_step_s = 1e-4;
  BulletScene scene(physics);
  scene.add_arm(arm, hand, q);
  scene.step();
  const ArmModel model(arm);
  const JointVector expected = model.mass_matrix(q).ldlt().solve(-model.gravity_torques(q));
  const JointVector measured = scene.joint_rates_rad_per_s(0) / physics.time_step_s;
  EXPECT_LT((measured - expected).norm(), 1e-3 * expected.norm()) << measured.transpose();
}

TEST(BulletScene, FreeFallMatchesHalfGTSquared) {
  const PhysicsSettings physics = shipped_physics();
  BulletScene scene(physics);
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.translation() = Eigen::Vector3d(0.0, 0.0, 2.0);
  scene.add_object(start, ObjectSettings{});
  const int steps = static_cast<int>(std::lround(0.5 / physics.time_step_s));
  for (int k = 0; k < steps; ++k) scene.step();
  const double t = steps * physics.time_step_s;
  const double fallen = 2.0 - scene.object_pose().translation().z();
  EXPECT_NEAR(fallen, 0.5 * physics.gravity_m_per_s2 * t * t,
              0.01 * 0.5 * physics.gravity_m_per_s2 * t * t);
}

// A fixed hand with the object's faces against its pads at t = 0, pads pushing at their force
// limit, the object's centre `grasp_offset_m` along the tool's x from the pads' centre (a
// gravity torque about the pads' normal). How far the object slides down and how far it turns
// over the 5 s after the grip has settled (0.5 s: the first steps let it sink a few
// millimetres while contact and friction build up).
struct Hold {
  double slip_m = 0.0;
  double turn_rad = 0.0;
};
Hold hold_over_five_seconds(const HandSettings& settings, const ObjectSettings& object,
                            double grasp_offset_m = 0.0) {
  BulletScene scene(shipped_physics());
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  HandSettings hand = settings;
  hand.open_gap_m = 2.0 * object.half_extents_m.y();  // the pads start on the faces
  scene.add_fixed_hand(tool, hand);
  Eigen::Isometry3d start = tool;
  start.translation().x() += grasp_offset_m;
  scene.add_object(start, object);
  scene.set_pad_target(0, 0.01, 0.0);  // past the faces: the force limit holds the pads on
  Eigen::Isometry3d settled = start;
  while (scene.time_s() < 5.5 - 1e-9) {
    scene.step();
    if (std::abs(scene.time_s() - 0.5) < 1e-9) settled = scene.object_pose();
  }
  const Eigen::Isometry3d end = scene.object_pose();
  return {settled.translation().z() - end.translation().z(),
          Eigen::AngleAxisd(settled.linear().transpose() * end.linear()).angle()};
}

HandSettings gripping(double friction, double grip_force_N) {
  HandSettings hand = shipped_hand();
  hand.friction = friction;
  hand.grip_force_N = grip_force_N;
  return hand;
}

TEST(BulletScene, TwoPadsHoldAboveTheFrictionLimitAndSlipBelowIt) {
  const ObjectSettings object;  // 2.05 kg
  const double weight = object.mass_kg * shipped_physics().gravity_m_per_s2;
  const double friction = 0.8;
  // The holding limit μ F = m g / 2, with 60 % to spare at the nominal friction.
  const double grip = 1.6 * weight / (2.0 * friction);
  EXPECT_LT(hold_over_five_seconds(gripping(friction, grip), object).slip_m, 1e-3);
  // Half the friction: μ F = 0.8 m g / 2, below the limit.
  ASSERT_LT(0.5 * friction * grip, weight / 2.0);
  EXPECT_GT(hold_over_five_seconds(gripping(0.5 * friction, grip), object).slip_m, 0.02);
}

// Bullet puts a pad's normal force on its contact points as its iterations happen to leave
// it, often all on one corner; the hold must not depend on the pad's size (without torsional
// friction, a 4 × 4 cm pad dropped the object that 3 × 4 cm pads held).
TEST(BulletScene, TheHoldDoesNotDependOnThePadsSize) {
  const ObjectSettings object;
  const double grip = 1.6 * object.mass_kg * shipped_physics().gravity_m_per_s2 / (2.0 * 0.8);
  for (const Eigen::Vector3d& half_extents :
       {Eigen::Vector3d(0.015, 0.005, 0.02), Eigen::Vector3d(0.02, 0.005, 0.02),
        Eigen::Vector3d(0.02, 0.003, 0.025), Eigen::Vector3d(0.01, 0.005, 0.01),
        Eigen::Vector3d(0.025, 0.005, 0.04)}) {
    HandSettings hand = gripping(0.8, grip);
    hand.pad_half_extents_m = half_extents;
    EXPECT_LT(hold_over_five_seconds(hand, object).slip_m, 1e-3) << half_extents.transpose();
  }
}

// Held 2 cm off its centre, the object's weight turns it about the pads' normal with m g d;
// the pads resist with up to 2 μ r F. At 60 % of that it stays put.
TEST(BulletScene, TwoPadsHoldAnObjectGraspedOffItsCentre) {
  const ObjectSettings object;
  const double weight = object.mass_kg * shipped_physics().gravity_m_per_s2;
  const HandSettings hand = shipped_hand();
  const double offset = 0.02;
  const double grip = weight * offset / (0.6 * 2.0 * 0.8 * hand.torsional_friction_radius_m);
  ASSERT_GT(0.8 * grip, weight);  // the weight itself is well inside the friction limit
  const Hold hold = hold_over_five_seconds(gripping(0.8, grip), object, offset);
  EXPECT_LT(hold.turn_rad, 1.0 * M_PI / 180.0);
  EXPECT_LT(hold.slip_m, 1e-3);
}

// A fixed hand holding the object with its pad axis tilted by `tilt_rad` from level: gravity
// pulls pads and object along the axis with (m + 2 m_pad) g sin(tilt). Returns the object's
// offset from the grasp point along the axis after 3 s.
double offset_on_a_tilted_axis(double tilt_rad, const HandSettings& settings) {
  const ObjectSettings object;
  BulletScene scene(shipped_physics());
  Eigen::Isometry3d tool(Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX()));
  tool.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  HandSettings hand = settings;
  hand.friction = 0.8;
  hand.grip_force_N = 70.0;
  hand.open_gap_m = 2.0 * object.half_extents_m.y();
  scene.add_fixed_hand(tool, hand);
  scene.add_object(tool, object);
  scene.set_pad_target(0, 0.01, 0.0);
  while (scene.time_s() < 3.0 - 1e-9) scene.step();
  return (tool.inverse() * scene.object_pose().translation()).y();
}

// The linkage is a spring on the pads' common displacement: the tilted load settles at
// load / stiffness off centre. Without it the pads, both at their force limit, hold the object
// in neutral balance and it slides down the axis until a pad reaches its target (1 cm past the
// face it started on).
TEST(BulletScene, PadLinkageHoldsTheObjectOffCentreByLoadOverStiffness) {
  const HandSettings hand = shipped_hand();
  ASSERT_GT(hand.centring_stiffness_N_per_m, 0.0);
  const double tilt = 5.0 * M_PI / 180.0;
  const double load = (ObjectSettings{}.mass_kg + 2.0 * hand.pad_mass_kg) *
                      shipped_physics().gravity_m_per_s2 * std::sin(tilt);
  const double expected = load / hand.centring_stiffness_N_per_m;
  EXPECT_NEAR(std::abs(offset_on_a_tilted_axis(tilt, hand)), expected, 0.15 * expected);
  HandSettings unlinked = hand;
  unlinked.centring_stiffness_N_per_m = unlinked.centring_damping_N_s_per_m = 0.0;
  EXPECT_GT(std::abs(offset_on_a_tilted_axis(tilt, unlinked)), 0.005);
}

}  // namespace
}  // namespace handover
