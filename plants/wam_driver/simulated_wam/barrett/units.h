#pragma once
// The simulated WAM's libbarrett (plants/wam_driver/simulated_wam/simulated_wam.hpp): the
// unit-tagged joint vectors of BARRETT_UNITS_TYPEDEFS, as Eigen column vectors (libbarrett's are
// too).
#include <Eigen/Core>
#include <cstddef>

namespace barrett {
namespace units {

// A fixed-size vector whose tag keeps positions, velocities and torques apart in the type system.
template <size_t N, typename Tag>
class Vector : public Eigen::Matrix<double, static_cast<int>(N), 1> {
 public:
  typedef Eigen::Matrix<double, static_cast<int>(N), 1> Base;
  Vector() : Base(Base::Zero()) {}
  template <typename Other>
  Vector(const Eigen::MatrixBase<Other>& other) : Base(other) {}  // NOLINT: as Eigen's
  using Base::operator=;
};

struct JointPositionsTag {};
struct JointVelocitiesTag {};
struct JointTorquesTag {};

}  // namespace units
}  // namespace barrett

#define BARRETT_UNITS_TYPEDEFS(dof)                                                    \
  typedef ::barrett::units::Vector<dof, ::barrett::units::JointPositionsTag> jp_type;  \
  typedef ::barrett::units::Vector<dof, ::barrett::units::JointVelocitiesTag> jv_type; \
  typedef ::barrett::units::Vector<dof, ::barrett::units::JointTorquesTag> jt_type
