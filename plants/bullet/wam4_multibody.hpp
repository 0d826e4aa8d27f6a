#pragma once
// From the WAM4's standard DH table and mass properties to btMultiBody links. Bullet puts each
// link's frame at its centre of mass on its principal axes (the inertia it takes is diagonal),
// so every body is a DH frame D followed by a body frame C = translate(c) · rotate(P), P the
// principal axes of the inertia about c. Internal to plants/bullet (Bullet types).
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>

#include "robot/wam4_model.hpp"

namespace handover::bullet_detail {

struct BodyFrame {
  double mass_kg = 0.0;
  Eigen::Vector3d center_of_mass_m = Eigen::Vector3d::Zero();    // c, in the DH frame
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();  // P, a rotation
  Eigen::Vector3d principal_inertia_kg_m2 = Eigen::Vector3d::Zero();
};

// c, P and the diagonal inertia of a body; a point mass gets a tiny inertia (Bullet needs > 0).
BodyFrame body_frame(const MassProperties& mass);

// What btMultiBody::setup{Revolute,Fixed} takes for a child whose DH frame is the parent's DH
// frame · Rz(q) · offset (revolute about the parent's z through its origin) or · offset (fixed).
struct LinkPlacement {
  btQuaternion rotation_parent_to_this;
  btVector3 joint_axis;           // in the child's frame
  btVector3 parent_com_to_pivot;  // in the parent's frame
  btVector3 pivot_to_com;         // in the child's frame
};
LinkPlacement link_placement(const BodyFrame& parent, const BodyFrame& child,
                             const Eigen::Isometry3d& offset);

// The standard DH transform Rz(0) · Tz(d) · Tx(a) · Rx(α).
Eigen::Isometry3d dh_offset(const DhRow& row);

btVector3 to_bullet(const Eigen::Vector3d& v);
Eigen::Vector3d from_bullet(const btVector3& v);
btQuaternion to_bullet(const Eigen::Quaterniond& q);
Eigen::Quaterniond from_bullet(const btQuaternion& q);

}  // namespace handover::bullet_detail
