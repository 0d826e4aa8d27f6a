#include "plants/bullet/wam4_multibody.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace handover::bullet_detail {

BodyFrame body_frame(const MassProperties& mass) {
  BodyFrame frame;
  frame.mass_kg = mass.mass_kg;
  frame.center_of_mass_m = mass.center_of_mass_m;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(
      mass.inertia_about_center_of_mass_kg_m2);
  frame.principal_axes = solver.eigenvectors();
  if (frame.principal_axes.determinant() < 0.0) frame.principal_axes.col(2) *= -1.0;
  constexpr double kSmallest_kg_m2 = 1e-6;
  frame.principal_inertia_kg_m2 = solver.eigenvalues().cwiseMax(kSmallest_kg_m2);
  return frame;
}

// Pivot at the parent's DH origin. In the parent's body frame it sits at −Pₚᵀ cₚ; the child's
// body frame, in the parent's DH frame after the joint, is R_A P_c at p_A + R_A c_c, so the
// rotation is Pₚᵀ R_A P_c, the axis (parent's z) in the child's frame P_cᵀ R_Aᵀ e_z and the
// pivot-to-centre vector (R_A P_c)ᵀ (p_A + R_A c_c). Bullet's quaternion maps parent vectors
// into the child's frame: the inverse of the child's orientation in the parent.
LinkPlacement link_placement(const BodyFrame& parent, const BodyFrame& child,
                             const Eigen::Isometry3d& offset) {
  const Eigen::Matrix3d rotation = offset.linear();
  const Eigen::Vector3d translation = offset.translation();
  const Eigen::Matrix3d child_in_parent =
      parent.principal_axes.transpose() * rotation * child.principal_axes;
  LinkPlacement placement;
  placement.rotation_parent_to_this =
      to_bullet(Eigen::Quaterniond(child_in_parent.transpose()).normalized());
  placement.joint_axis =
      to_bullet(child.principal_axes.transpose() * rotation.transpose() * Eigen::Vector3d::UnitZ());
  placement.parent_com_to_pivot =
      to_bullet(-parent.principal_axes.transpose() * parent.center_of_mass_m);
  placement.pivot_to_com = to_bullet((rotation * child.principal_axes).transpose() *
                                     (translation + rotation * child.center_of_mass_m));
  return placement;
}

Eigen::Isometry3d dh_offset(const DhRow& row) {
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.translation() = Eigen::Vector3d(row.a_m, 0.0, row.d_m);
  offset.linear() = Eigen::AngleAxisd(row.alpha_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return offset;
}

btVector3 to_bullet(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d from_bullet(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion to_bullet(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }
Eigen::Quaterniond from_bullet(const btQuaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }

}  // namespace handover::bullet_detail
