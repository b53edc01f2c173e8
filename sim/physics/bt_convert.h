#pragma once
// Eigen <-> Bullet conversions. Bullet is built double precision (BT_USE_DOUBLE_PRECISION), so
// these are exact copies, not roundings.

#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>

namespace handover::sim {

inline btVector3 toBt(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
inline Eigen::Vector3d toEigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

inline btMatrix3x3 toBtBasis(const Eigen::Matrix3d& m) {
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
}
inline Eigen::Matrix3d toEigen(const btMatrix3x3& m) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      out(r, c) = m[r][c];
    }
  }
  return out;
}

inline btTransform toBtTransform(const Eigen::Isometry3d& T) {
  return btTransform(toBtBasis(Eigen::Matrix3d(T.linear())),
                     toBt(Eigen::Vector3d(T.translation())));
}
inline Eigen::Isometry3d toEigen(const btTransform& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = toEigen(T.getBasis());
  out.translation() = toEigen(T.getOrigin());
  return out;
}

}  // namespace handover::sim
