#include "plants/bullet/bullet_scene.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

#include "plants/bullet/wam4_multibody.hpp"

namespace handover {
namespace {

using namespace bullet_detail;

// Collision groups: pads touch only the object; the object touches pads and supports.
constexpr int kPadGroup = 1 << 6;
constexpr int kObjectGroup = 1 << 7;
constexpr int kSupportGroup = 1 << 8;
constexpr int kNotAPad = -1;

struct Hand {
  btMultiBody* body = nullptr;                        // owned by World::bodies
  int arm_joints = 0;                                 // 4 on an arm, 0 for a fixed hand
  int hand_link = -1;                                 // the link the pads ride on (-1: the base)
  BodyFrame hand_frame;                               // its body frame in the tool-plate frame
  std::array<BodyFrame, kArmJointCount> link_frames;  // each arm link's, in its DH frame
  std::array<int, 2> pad_links = {0, 0};
  std::array<btMultiBodyJointMotor*, 2> pad_motors = {nullptr, nullptr};
  double viscous[kArmJointCount] = {};
  double centring_stiffness = 0.0, centring_damping = 0.0, grip_force_N = 0.0;
  JointTorques torques_N_m = JointTorques::Zero();
  double normal_force_N = 0.0;
};

// The linkage's force on the pads: each pad's joint coordinate runs inwards, so the pads'
// common displacement along the tool's +y is half their difference; the spring pulls it back,
// half on each pad, with at most the grip force on either (a linkage cannot push harder than
// its actuator).
void apply_linkage(Hand& hand) {
  if (hand.centring_stiffness <= 0.0 && hand.centring_damping <= 0.0) return;
  btMultiBody& body = *hand.body;
  const auto [a, b] = hand.pad_links;
  const double offset = 0.5 * (body.getJointPos(b) - body.getJointPos(a));
  const double rate = 0.5 * (body.getJointVel(b) - body.getJointVel(a));
  const double force =
      std::clamp(0.5 * (hand.centring_stiffness * offset + hand.centring_damping * rate),
                 -hand.grip_force_N, hand.grip_force_N);
  body.addJointTorque(a, force);
  body.addJointTorque(b, -force);
}

Eigen::Isometry3d pose_of(const btTransform& transform) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = from_bullet(transform.getOrigin());
  pose.linear() = from_bullet(transform.getRotation()).toRotationMatrix();
  return pose;
}

SceneBox box_of(const btCollisionObject& object, SceneBox::Kind kind, int hand) {
  const auto& shape = static_cast<const btBoxShape&>(*object.getCollisionShape());
  return {kind, hand, from_bullet(shape.getHalfExtentsWithMargin()),
          pose_of(object.getWorldTransform())};
}

// Where the DH frame of a link whose body frame in it is `frame` sits in the world: the body
// frame is C = (c, P) in the DH frame, so the DH origin is at −Pᵀ c in the body frame.
Eigen::Vector3d dh_origin(const btMultiBody& body, int link, const BodyFrame& frame) {
  return from_bullet(body.localPosToWorld(
      link,
      to_bullet(Eigen::Vector3d(-frame.principal_axes.transpose() * frame.center_of_mass_m))));
}

}  // namespace

struct BulletScene::World {
  explicit World(const PhysicsSettings& settings)
      : dispatcher(&configuration),
        world(&dispatcher, &broadphase, &solver, &configuration),
        physics(settings) {
    world.setGravity(btVector3(0.0, 0.0, -settings.gravity_m_per_s2));
    world.getSolverInfo().m_numIterations = settings.solver_iterations;
    world.getSolverInfo().m_minimumSolverBatchSize = 1;
    world.getSolverInfo().m_leastSquaresResidualThreshold = settings.solver_residual_threshold;
  }
  ~World() {
    for (auto& motor : motors) world.removeMultiBodyConstraint(motor.get());
    for (auto& collider : colliders) world.removeCollisionObject(collider.get());
    for (auto& body : bodies) world.removeMultiBody(body.get());
    if (object) world.removeRigidBody(object.get());
    for (auto& support : supports) world.removeCollisionObject(support.get());
  }

  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world;
  PhysicsSettings physics;
  double time_s = 0.0;

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBody>> bodies;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;
  std::vector<std::unique_ptr<btCollisionObject>> supports;
  std::unique_ptr<btDefaultMotionState> object_motion;
  std::unique_ptr<btRigidBody> object;
  std::vector<Hand> hands;

  btBoxShape* box(const Eigen::Vector3d& half_extents_m) {
    shapes.push_back(std::make_unique<btBoxShape>(to_bullet(half_extents_m)));
    return static_cast<btBoxShape*>(shapes.back().get());
  }

  btMultiBodyJointMotor* motor(btMultiBody* body, int link, double max_force_N) {
    motors.push_back(std::make_unique<btMultiBodyJointMotor>(body, link, 0.0,
                                                             max_force_N * physics.time_step_s));
    world.addMultiBodyConstraint(motors.back().get());
    return motors.back().get();
  }

  // Two pads on prismatic joints, children of `parent_link` (whose body frame in the
  // tool-plate frame is `parent`), at the end of the body's links.
  void add_pads(Hand& hand, int first_pad_link, const HandSettings& settings) {
    const Eigen::Vector3d e = settings.pad_half_extents_m;
    const BodyFrame& parent = hand.hand_frame;
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? 1.0 : -1.0;
      const int link = first_pad_link + side;
      const Eigen::Vector3d center =
          settings.grasp_center_in_tool_m +
          sign * (0.5 * settings.open_gap_m + e.y()) * Eigen::Vector3d::UnitY();
      const double m = settings.pad_mass_kg;
      const btVector3 inertia(m / 3.0 * (e.y() * e.y() + e.z() * e.z()),
                              m / 3.0 * (e.x() * e.x() + e.z() * e.z()),
                              m / 3.0 * (e.x() * e.x() + e.y() * e.y()));
      const Eigen::Matrix3d to_parent = parent.principal_axes.transpose();
      hand.body->setupPrismatic(
          link, m, inertia, hand.hand_link, to_bullet(Eigen::Quaterniond(to_parent.transpose())),
          to_bullet(Eigen::Vector3d(-sign * Eigen::Vector3d::UnitY())),
          to_bullet(to_parent * (center - parent.center_of_mass_m)), btVector3(0, 0, 0), true);
      hand.pad_links[side] = link;
    }
  }

  void finish_hand(Hand& hand, const HandSettings& settings) {
    hand.centring_stiffness = settings.centring_stiffness_N_per_m;
    hand.centring_damping = settings.centring_damping_N_s_per_m;
    hand.grip_force_N = settings.grip_force_N;
    btMultiBody* body = hand.body;
    body->setCanSleep(false);
    body->setHasSelfCollision(false);
    body->setLinearDamping(0.0);
    body->setAngularDamping(0.0);
    body->setUseGyroTerm(true);
    body->finalizeMultiDof();
    world.addMultiBody(body, 0, 0);
    for (int side = 0; side < 2; ++side) {
      auto collider = std::make_unique<btMultiBodyLinkCollider>(body, hand.pad_links[side]);
      collider->setCollisionShape(box(settings.pad_half_extents_m));
      collider->setFriction(settings.friction);
      // Bullet's torsional coefficient of a pair is s_pad f_object + s_object f_pad; the
      // object's f is 1 and its s 0, so this is the pair's μ r.
      collider->setSpinningFriction(settings.friction * settings.torsional_friction_radius_m);
      collider->setUserIndex(static_cast<int>(hands.size()));
      world.addCollisionObject(collider.get(), kPadGroup, kObjectGroup);
      body->getLink(hand.pad_links[side]).m_collider = collider.get();
      colliders.push_back(std::move(collider));
      hand.pad_motors[side] = motor(body, hand.pad_links[side], settings.grip_force_N);
      hand.pad_motors[side]->setPositionTarget(0.0, 0.1);
    }
    refresh_transforms(body);
    hands.push_back(hand);
  }

  static void refresh_transforms(btMultiBody* body) {
    btAlignedObjectArray<btQuaternion> rotations;
    btAlignedObjectArray<btVector3> origins;
    body->updateCollisionObjectWorldTransforms(rotations, origins);
  }

  const Hand& hand(int index) const {
    if (index < 0 || index >= static_cast<int>(hands.size()))
      throw std::out_of_range("Bullet scene: no hand " + std::to_string(index));
    return hands[index];
  }
  Hand& hand(int index) { return const_cast<Hand&>(std::as_const(*this).hand(index)); }
};

BulletScene::BulletScene(const PhysicsSettings& physics)
    : world_(std::make_unique<World>(physics)) {}

BulletScene::~BulletScene() = default;

int BulletScene::add_arm(const Wam4Parameters& arm, const HandSettings& settings,
                         const JointVector& joint_angles_rad) {
  World& w = *world_;
  constexpr int kLinks = kArmJointCount + 1 + 2;  // joints, hand (fixed), two pads
  auto body = std::make_unique<btMultiBody>(kLinks, 1.0, btVector3(1.0, 1.0, 1.0), true, false);
  body->setBasePos(to_bullet(arm.base_in_world.translation()));
  body->setWorldToBaseRot(
      to_bullet(Eigen::Quaterniond(arm.base_in_world.linear()).conjugate().normalized()));
  Hand hand;
  hand.body = body.get();
  hand.arm_joints = kArmJointCount;
  BodyFrame parent;  // the base: its DH frame, unit mass
  for (int j = 0; j < kArmJointCount; ++j) {
    const ArmJoint& joint = arm.joints[j];
    const BodyFrame child = body_frame(joint.link);
    const LinkPlacement p = link_placement(parent, child, dh_offset(joint.dh));
    body->setupRevolute(j, child.mass_kg, to_bullet(child.principal_inertia_kg_m2), j - 1,
                        p.rotation_parent_to_this, p.joint_axis, p.parent_com_to_pivot,
                        p.pivot_to_com, true);
    hand.viscous[j] = joint.viscous_friction_N_m_s_per_rad;
    hand.link_frames[j] = child;
    parent = child;
  }
  // The hand (the arm file's payload less the pads) rides on the tool plate.
  MassProperties payload = arm.payload;
  payload.mass_kg = std::max(payload.mass_kg - 2.0 * settings.pad_mass_kg, 0.01);
  hand.hand_frame = body_frame(payload);
  hand.hand_link = kArmJointCount;
  const LinkPlacement p = link_placement(parent, hand.hand_frame, dh_offset(arm.tool));
  body->setupFixed(kArmJointCount, hand.hand_frame.mass_kg,
                   to_bullet(hand.hand_frame.principal_inertia_kg_m2), kArmJointCount - 1,
                   p.rotation_parent_to_this, p.parent_com_to_pivot, p.pivot_to_com);
  w.add_pads(hand, kArmJointCount + 1, settings);
  for (int j = 0; j < kArmJointCount; ++j) body->setJointPos(j, joint_angles_rad(j));
  w.bodies.push_back(std::move(body));
  w.finish_hand(hand, settings);
  // Coulomb friction: a velocity motor holding q̇ = 0 with at most F_c of torque.
  for (int j = 0; j < kArmJointCount; ++j)
    w.motor(hand.body, j, arm.joints[j].coulomb_friction_N_m);
  return static_cast<int>(w.hands.size()) - 1;
}

int BulletScene::add_fixed_hand(const Eigen::Isometry3d& tool_pose, const HandSettings& settings) {
  World& w = *world_;
  auto body = std::make_unique<btMultiBody>(2, 1.0, btVector3(1.0, 1.0, 1.0), true, false);
  body->setBasePos(to_bullet(tool_pose.translation()));
  body->setWorldToBaseRot(
      to_bullet(Eigen::Quaterniond(tool_pose.linear()).conjugate().normalized()));
  Hand hand;
  hand.body = body.get();
  w.add_pads(hand, 0, settings);
  w.bodies.push_back(std::move(body));
  w.finish_hand(hand, settings);
  return static_cast<int>(w.hands.size()) - 1;
}

void BulletScene::add_object(const Eigen::Isometry3d& pose, const ObjectSettings& object) {
  World& w = *world_;
  if (w.object) throw std::logic_error("Bullet scene: the object is already there");
  btBoxShape* shape = w.box(object.half_extents_m);
  btVector3 inertia;
  shape->calculateLocalInertia(object.mass_kg, inertia);
  btTransform transform(to_bullet(Eigen::Quaterniond(pose.linear())),
                        to_bullet(pose.translation()));
  w.object_motion = std::make_unique<btDefaultMotionState>(transform);
  btRigidBody::btRigidBodyConstructionInfo info(object.mass_kg, w.object_motion.get(), shape,
                                                inertia);
  info.m_friction = 1.0;  // Bullet multiplies the two surfaces' coefficients
  w.object = std::make_unique<btRigidBody>(info);
  w.object->setActivationState(DISABLE_DEACTIVATION);
  w.world.addRigidBody(w.object.get(), kObjectGroup, kPadGroup | kSupportGroup);
  w.object->setUserIndex(kNotAPad);
}

void BulletScene::add_support(const Eigen::Vector3d& top_center_m,
                              const Eigen::Vector3d& half_extents_m, double friction) {
  World& w = *world_;
  auto table = std::make_unique<btCollisionObject>();
  table->setCollisionShape(w.box(half_extents_m));
  table->setWorldTransform(
      btTransform(btQuaternion::getIdentity(),
                  to_bullet(top_center_m - half_extents_m.z() * Eigen::Vector3d::UnitZ())));
  table->setFriction(friction);
  table->setUserIndex(kNotAPad);
  w.world.addCollisionObject(table.get(), kSupportGroup, kObjectGroup);
  w.supports.push_back(std::move(table));
}

void BulletScene::set_joint_torques(int arm, const JointTorques& torques_N_m) {
  world_->hand(arm).torques_N_m = torques_N_m;
}

void BulletScene::set_pad_target(int hand, double closure_m, double closure_rate_m_per_s) {
  for (btMultiBodyJointMotor* motor : world_->hand(hand).pad_motors) {
    motor->setPositionTarget(closure_m, 0.1);
    motor->setVelocityTarget(closure_rate_m_per_s, 1.0);
  }
}

void BulletScene::set_grip_force(int index, double force_N) {
  Hand& hand = world_->hand(index);
  hand.grip_force_N = force_N;
  for (btMultiBodyJointMotor* motor : hand.pad_motors)
    motor->setMaxAppliedImpulse(force_N * world_->physics.time_step_s);
}

void BulletScene::step() {
  World& w = *world_;
  for (Hand& hand : w.hands)
    for (int j = 0; j < hand.arm_joints; ++j)
      hand.body->addJointTorque(j,
                                hand.torques_N_m(j) - hand.viscous[j] * hand.body->getJointVel(j));
  for (Hand& hand : w.hands) apply_linkage(hand);
  w.world.stepSimulation(w.physics.time_step_s, 0, w.physics.time_step_s);
  w.time_s += w.physics.time_step_s;
  for (Hand& hand : w.hands) hand.normal_force_N = 0.0;
  const int manifolds = w.dispatcher.getNumManifolds();
  for (int i = 0; i < manifolds; ++i) {
    const btPersistentManifold* manifold = w.dispatcher.getManifoldByIndexInternal(i);
    const int pad_hand =
        std::max(manifold->getBody0()->getUserIndex(), manifold->getBody1()->getUserIndex());
    const bool with_object =
        manifold->getBody0() == w.object.get() || manifold->getBody1() == w.object.get();
    if (pad_hand == kNotAPad || !with_object) continue;
    for (int k = 0; k < manifold->getNumContacts(); ++k)
      w.hands[pad_hand].normal_force_N +=
          manifold->getContactPoint(k).getAppliedImpulse() / w.physics.time_step_s;
  }
}

double BulletScene::time_s() const { return world_->time_s; }
double BulletScene::time_step_s() const { return world_->physics.time_step_s; }

JointVector BulletScene::joint_angles_rad(int arm) const {
  const Hand& hand = world_->hand(arm);
  JointVector q;
  for (int j = 0; j < kArmJointCount; ++j) q(j) = hand.body->getJointPos(j);
  return q;
}

JointVector BulletScene::joint_rates_rad_per_s(int arm) const {
  const Hand& hand = world_->hand(arm);
  JointVector rates;
  for (int j = 0; j < kArmJointCount; ++j) rates(j) = hand.body->getJointVel(j);
  return rates;
}

Eigen::Isometry3d BulletScene::tool_pose(int index) const {
  const Hand& hand = world_->hand(index);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (hand.hand_link < 0) {
    pose.translation() = from_bullet(hand.body->getBasePos());
    pose.linear() = from_bullet(hand.body->getWorldToBaseRot()).conjugate().toRotationMatrix();
    return pose;
  }
  // The hand's body frame is C = (c, P) in the tool plate.
  pose.translation() = dh_origin(*hand.body, hand.hand_link, hand.hand_frame);
  const btMatrix3x3 body_to_world =
      hand.body->localFrameToWorld(hand.hand_link, btMatrix3x3::getIdentity());
  Eigen::Matrix3d rotation;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rotation(r, c) = body_to_world[r][c];
  pose.linear() = rotation * hand.hand_frame.principal_axes.transpose();
  return pose;
}

std::vector<SceneBox> BulletScene::boxes() const {
  const World& w = *world_;
  std::vector<SceneBox> boxes;
  for (size_t h = 0; h < w.hands.size(); ++h)
    for (int link : w.hands[h].pad_links)
      boxes.push_back(box_of(*w.hands[h].body->getLink(link).m_collider, SceneBox::Kind::pad,
                             static_cast<int>(h)));
  if (w.object) boxes.push_back(box_of(*w.object, SceneBox::Kind::object, -1));
  for (const auto& support : w.supports)
    boxes.push_back(box_of(*support, SceneBox::Kind::support, -1));
  return boxes;
}

std::vector<Eigen::Vector3d> BulletScene::chain_m(int index) const {
  const Hand& hand = world_->hand(index);
  std::vector<Eigen::Vector3d> chain = {from_bullet(hand.body->getBasePos())};
  for (int j = 0; j < hand.arm_joints; ++j)
    chain.push_back(dh_origin(*hand.body, j, hand.link_frames[j]));
  chain.push_back(tool_pose(index).translation());
  return chain;
}

double BulletScene::pad_closure_m(int index) const {
  const Hand& hand = world_->hand(index);
  return 0.5 *
         (hand.body->getJointPos(hand.pad_links[0]) + hand.body->getJointPos(hand.pad_links[1]));
}

Eigen::Isometry3d BulletScene::object_pose() const {
  return pose_of(world_->object->getWorldTransform());
}

Eigen::Vector3d BulletScene::object_velocity_m_per_s() const {
  return from_bullet(world_->object->getLinearVelocity());
}

double BulletScene::normal_force_on_object_N(int hand) const {
  return world_->hand(hand).normal_force_N;
}

}  // namespace handover
