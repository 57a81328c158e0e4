// Rotations: elementary rotations about x, y, z (thesis §2.2, with the
// erratum in Ry corrected), roll-pitch-yaw, cheap right-multiplication by an
// axis rotation, and the rotation error (log map) used by the numeric IK.
#pragma once

#include "legkit/core/scalar.hpp"

#include <Eigen/Geometry>  // cross products


namespace legkit {

/// A coordinate axis of a frame.
enum class Axis : int { X = 0, Y = 1, Z = 2 };

// The entries one by one: Eigen's comma initialiser is slow to compile.
template <class Scalar_> Mat3<Scalar_> rot_x(const Scalar_& angle) {
  using std::cos; using std::sin;
  const Scalar_ c = cos(angle), s = sin(angle);
  Mat3<Scalar_> R;
  R(0, 0) = Scalar_(1), R(0, 1) = Scalar_(0), R(0, 2) = Scalar_(0);
  R(1, 0) = Scalar_(0), R(1, 1) = c, R(1, 2) = -s;
  R(2, 0) = Scalar_(0), R(2, 1) = s, R(2, 2) = c;
  return R;
}

template <class Scalar_> Mat3<Scalar_> rot_y(const Scalar_& angle) {
  using std::cos; using std::sin;
  const Scalar_ c = cos(angle), s = sin(angle);
  Mat3<Scalar_> R;
  R(0, 0) = c, R(0, 1) = Scalar_(0), R(0, 2) = s;
  R(1, 0) = Scalar_(0), R(1, 1) = Scalar_(1), R(1, 2) = Scalar_(0);
  R(2, 0) = -s, R(2, 1) = Scalar_(0), R(2, 2) = c;
  return R;
}

template <class Scalar_> Mat3<Scalar_> rot_z(const Scalar_& angle) {
  using std::cos; using std::sin;
  const Scalar_ c = cos(angle), s = sin(angle);
  Mat3<Scalar_> R;
  R(0, 0) = c, R(0, 1) = -s, R(0, 2) = Scalar_(0);
  R(1, 0) = s, R(1, 1) = c, R(1, 2) = Scalar_(0);
  R(2, 0) = Scalar_(0), R(2, 1) = Scalar_(0), R(2, 2) = Scalar_(1);
  return R;
}

/// R = Rz(yaw)·Ry(pitch)·Rx(roll), the URDF/REP-103 roll-pitch-yaw convention.
template <class Scalar_>
Mat3<Scalar_> rpy(const Scalar_& roll, const Scalar_& pitch, const Scalar_& yaw) {
  return rot_z(yaw) * rot_y(pitch) * rot_x(roll);
}

/// Unit vector of an axis, with a sign.
template <class Scalar_, Axis A, int Sign = 1> Vec3<Scalar_> axis_vector() {
  Vec3<Scalar_> v = Vec3<Scalar_>::Zero();
  v(static_cast<int>(A)) = Scalar_(Sign);
  return v;
}

namespace detail {

/// R <- R·Rot_A(angle) given c = cos(angle), s = sin(angle): two columns change,
/// twelve multiplications instead of a 3×3 product.
template <Axis A, class Derived, class S>
void post_rotate(Eigen::MatrixBase<Derived>& R, const S& c, const S& s) {
  constexpr int i = (static_cast<int>(A) + 1) % 3;  // the two columns that turn
  constexpr int j = (static_cast<int>(A) + 2) % 3;
  const Vec3<S> ci = R.col(i), cj = R.col(j);
  R.col(i) = c * ci + s * cj;
  R.col(j) = c * cj - s * ci;
}

/// Rot_A(angle)·v given c and s.
template <Axis A, class S> Vec3<S> rotate_vector(const Vec3<S>& v, const S& c, const S& s) {
  constexpr int i = (static_cast<int>(A) + 1) % 3;
  constexpr int j = (static_cast<int>(A) + 2) % 3;
  Vec3<S> out = v;
  out(i) = c * v(i) - s * v(j);
  out(j) = s * v(i) + c * v(j);
  return out;
}

}  // namespace detail

/// The rotation vector w (axis times angle, |w| <= pi) with exp([w]x)·R_current
/// = R_target, i.e. the error expressed in the frame both are given in. The
/// log map of SO(3), written out (no quaternion round trip), exact near 0 and pi.
template <class Scalar_>
Vec3<Scalar_> rotation_error(const Mat3<Scalar_>& R_target, const Mat3<Scalar_>& R_current) {
  using std::atan2; using std::sqrt;
  using S = Scalar_;
  const Mat3<S> R = R_target * R_current.transpose();
  const Vec3<S> v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin(a) n
  const S sin2 = v.norm();                                                  // 2 sin(a)
  const S cos2 = R.trace() - S(1);                                          // 2 cos(a)
  const S angle = atan2(sin2, cos2);
  if (cos2 > S(-1.9)) {  // a < ~172°: the skew part gives the axis robustly
    const S scale = sin2 > S(8) * std::numeric_limits<S>::epsilon() ? angle / sin2 : S(0.5);
    return v * scale;
  }
  // Near pi: n n^T = (R + R^T)/2 - cos(a) I, from its largest diagonal entry;
  // the sign of the axis from the skew part. (Element by element: Eigen's
  // expressions for this rare branch cost more compile time than the rest.)
  const S c = cos2 / S(2);
  const auto B = [&](int i, int j) { return (R(i, j) + R(j, i)) / S(2) - (i == j ? c : c * S(0)); };
  int k = 0;
  if (B(1, 1) > B(k, k)) k = 1;
  if (B(2, 2) > B(k, k)) k = 2;
  const S root = sqrt(B(k, k) > S(0) ? B(k, k) : S(1));
  Vec3<S> n(B(0, k) / root, B(1, k) / root, B(2, k) / root);
  if (n.dot(v) < S(0)) n = -n;
  return n.normalized() * angle;
}

}  // namespace legkit
