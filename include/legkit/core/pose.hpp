// A rigid transform X_AB (pose of frame B in frame A) as rotation + translation,
// the homogeneous 4×4 of thesis §2.2 without the constant last row.
#pragma once

#include "legkit/core/scalar.hpp"

namespace legkit {

/// Invariant: R is a rotation matrix (orthonormal, det +1).
template <class Scalar_> struct Pose {
  Mat3<Scalar_> R = Mat3<Scalar_>::Identity();
  Vec3<Scalar_> p = Vec3<Scalar_>::Zero();

  static Pose identity() { return Pose{}; }

  /// X_AC = X_AB * X_BC.
  Pose operator*(const Pose& X_BC) const { return Pose{R * X_BC.R, R * X_BC.p + p}; }

  /// p_A = X_AB * p_B (a point).
  Vec3<Scalar_> operator*(const Vec3<Scalar_>& p_B) const { return R * p_B + p; }

  Pose inverse() const {
    Pose X;
    X.R = R.transpose();
    X.p = -(X.R * p);
    return X;
  }

  template <class Other> Pose<Other> cast() const {
    return Pose<Other>{R.template cast<Other>(), p.template cast<Other>()};
  }
};

}  // namespace legkit
