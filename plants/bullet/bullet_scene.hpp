#pragma once
// The Bullet scene of the hand-over (Bullet 3, double precision): each WAM4 arm a btMultiBody
// of revolute joints with the arm file's link masses, inertias and joint friction, driven by
// joint torques; on its tool plate a hand of two opposing finger pads on prismatic joints,
// position-controlled with a force limit; the object a free rigid box; a table it starts on
// and the floor. Only pads, object, table and floor collide (pads with the object, the object
// with everything); arm links pass through each other. Bullet's types stay in the .cpp files:
// this header speaks Eigen.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "robot/wam4_model.hpp"

namespace handover {

struct PhysicsSettings {
  double time_step_s = 0.002;  // fixed: every step is one Bullet step of exactly this length
  int solver_iterations = 10;  // at most, the same on every run: deterministic
  // The solver stops early once the squared residual of an iteration is below this (0: never).
  double solver_residual_threshold = 1e-8;
  double gravity_m_per_s2 = 9.81;
};

// A hand: two pads facing each other across the tool plate's y axis (horizontal whenever
// q3 = 0), centred on the grasp point. Each pad's joint coordinate is how far it has moved in
// from fully open.
struct HandSettings {
  Eigen::Vector3d grasp_center_in_tool_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d pad_half_extents_m = Eigen::Vector3d(0.015, 0.005, 0.02);  // tool x, y, z
  double pad_mass_kg = 0.1;
  double open_gap_m = 0.12;    // between the pads' faces when open
  double grip_force_N = 40.0;  // each pad's actuator force limit
  double friction = 0.8;       // pad-object Coulomb coefficient
  // A pad presses a patch, not a point: the friction torque about its normal is at most
  // μ · this radius · the normal force (2/3 of a uniformly pressed disc's radius). Bullet
  // spreads a pad's normal force over its contact points arbitrarily, often all on one
  // corner, so without it the patch's torsional grip would be left to chance.
  double torsional_friction_radius_m = 0.013;
  // The parallel gripper's linkage: a spring-damper that keeps the pads symmetric about the
  // grasp point (a pad displaced with the other pushes back), so the pads centre what they
  // close on instead of leaving it wherever the first pad pushed it.
  double centring_stiffness_N_per_m = 0.0;
  double centring_damping_N_s_per_m = 0.0;
};

struct ObjectSettings {
  Eigen::Vector3d half_extents_m = Eigen::Vector3d(0.03, 0.03, 0.05);
  double mass_kg = 2.05;
};

// A box there is to draw (a debug view): a pad, the object or a support, where it is now.
struct SceneBox {
  enum class Kind { pad, object, support };
  Kind kind = Kind::object;
  int hand = -1;  // a pad's hand; -1 for the object and supports
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre and axes in the world
};

class BulletScene {
 public:
  explicit BulletScene(const PhysicsSettings& physics);
  ~BulletScene();
  BulletScene(const BulletScene&) = delete;
  BulletScene& operator=(const BulletScene&) = delete;

  // An arm at rest at `joint_angles_rad` with its hand open; returns its index (0, 1, ...),
  // which is also its hand's index.
  int add_arm(const Wam4Parameters& arm, const HandSettings& hand,
              const JointVector& joint_angles_rad);
  // A hand alone, fixed in the world with its tool plate at `tool_pose`; returns its index.
  int add_fixed_hand(const Eigen::Isometry3d& tool_pose, const HandSettings& hand);
  void add_object(const Eigen::Isometry3d& pose, const ObjectSettings& object);
  // A static box (a table, the floor) whose top face is centred at `top_center_m`; `friction`
  // is its Coulomb coefficient with the object.
  void add_support(const Eigen::Vector3d& top_center_m, const Eigen::Vector3d& half_extents_m,
                   double friction);

  // Held until set again (the controller's zero-order hold).
  void set_joint_torques(int arm, const JointTorques& torques_N_m);
  // Where each pad of the hand should be, in metres in from open (0 open; open_gap_m / 2 meets
  // in the middle), and how fast the target moves; the force limit caps what the pad pushes.
  void set_pad_target(int hand, double closure_m, double closure_rate_m_per_s);
  // The pad's actuator force limit (a stuck or weak hand, a trial's grip).
  void set_grip_force(int hand, double force_N);

  void step();  // one physics step
  double time_s() const;
  double time_step_s() const;

  JointVector joint_angles_rad(int arm) const;
  JointVector joint_rates_rad_per_s(int arm) const;
  // The tool plate's pose in the world as Bullet's link transforms place it.
  Eigen::Isometry3d tool_pose(int hand) const;
  double pad_closure_m(int hand) const;  // the pads' mean joint coordinate
  Eigen::Isometry3d object_pose() const;
  Eigen::Vector3d object_velocity_m_per_s() const;
  // Every box: each hand's two pads (hand by hand), the object, then the supports as added.
  std::vector<SceneBox> boxes() const;
  // The hand's chain in the world, to draw an arm as a polyline: its base, the origin of the
  // DH frame after each joint (J1..J4) and the tool plate's origin. A fixed hand's chain is
  // its tool plate twice (base and tool).
  std::vector<Eigen::Vector3d> chain_m(int hand) const;
  // Sum of the normal forces of the hand's pads on the object over the last step.
  double normal_force_on_object_N(int hand) const;

 private:
  struct World;
  std::unique_ptr<World> world_;
};

}  // namespace handover
