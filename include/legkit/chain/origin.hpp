// Joint placements as model files give them: a translation and a rotation as
// roll-pitch-yaw (URDF), a quaternion (MJCF quat), an axis and angle (MJCF
// axisangle) or a rotation matrix. The aggregate stores the form it was given
// in (constexpr: no trigonometry); the rotation matrix is formed once, when a
// Model is built from it (origin_rotation()).
#pragma once

#include "legkit/core/rotation.hpp"

#include <array>
#include <cmath>

namespace legkit {

/// How Origin::rotation holds the placement's rotation.
enum class RotationForm : unsigned char {
  rpy,         ///< roll, pitch, yaw: R = Rz(yaw)·Ry(pitch)·Rx(roll) (URDF convention)
  quaternion,  ///< rotation[0..3] = (w, x, y, z), MJCF/Eigen order; normalised when used
  axis_angle,  ///< rotation[0..2] = axis (normalised when used), rotation[3] = angle, rad
  matrix,      ///< rotation[0..8] = R row by row (a rotation; see origin_rotation())
};

/// Placement of a joint frame in the previous body frame: translation x, y, z
/// (m), then the rotation in one of the forms above. Aggregate initialisation
/// {x, y, z, roll, pitch, yaw} gives the roll-pitch-yaw form; the factories
/// below give the others.
template <class Scalar_> struct Origin {
  Scalar_ x{}, y{}, z{};
  Scalar_ roll{}, pitch{}, yaw{};  ///< rad, form == rpy
  RotationForm form = RotationForm::rpy;
  std::array<Scalar_, 9> rotation{};  ///< the other forms, see RotationForm

  /// Roll, pitch, yaw (rad), as {x, y, z, roll, pitch, yaw}.
  static constexpr Origin from_rpy(Scalar_ px, Scalar_ py, Scalar_ pz, Scalar_ r, Scalar_ p, Scalar_ w) noexcept {
    return Origin{px, py, pz, r, p, w};
  }
  /// The quaternion (w, qx, qy, qz); need not be normalised.
  static constexpr Origin from_quaternion(Scalar_ px, Scalar_ py, Scalar_ pz, Scalar_ w, Scalar_ qx, Scalar_ qy,
                                          Scalar_ qz) noexcept {
    Origin o{px, py, pz};
    o.form = RotationForm::quaternion;
    o.rotation = {w, qx, qy, qz};
    return o;
  }
  /// Rotation by angle (rad) about axis (ax, ay, az); the axis need not be a unit vector.
  static constexpr Origin from_axis_angle(Scalar_ px, Scalar_ py, Scalar_ pz, Scalar_ ax, Scalar_ ay, Scalar_ az,
                                          Scalar_ angle) noexcept {
    Origin o{px, py, pz};
    o.form = RotationForm::axis_angle;
    o.rotation = {ax, ay, az, angle};
    return o;
  }
  /// R given row by row: {r00, r01, r02, r10, ..., r22}.
  static constexpr Origin from_matrix(Scalar_ px, Scalar_ py, Scalar_ pz, const std::array<Scalar_, 9>& R) noexcept {
    Origin o{px, py, pz};
    o.form = RotationForm::matrix;
    o.rotation = R;
    return o;
  }
};

/// Whether origin_rotation() can form a rotation from o as given: finite
/// numbers, a nonzero quaternion or axis, a matrix within 1e-6 of a rotation
/// (det +1). origin_rotation() of an invalid origin is the identity.
template <class G> bool origin_is_valid(const Origin<G>& o) noexcept;

namespace detail {
template <class G> std::array<double, 9> rotation_values(const Origin<G>& o) noexcept {
  std::array<double, 9> v{};
  for (std::size_t k = 0; k < 9; ++k) v[k] = static_cast<double>(detail::value_of(o.rotation[k]));
  return v;
}
/// The forms' rotations in plain scalar code (row-major 3×3): this runs at
/// model construction only, and Eigen's Quaternion/AngleAxis cost most of a
/// second of compile time in every translation unit that builds a model.
/// The norms are summed in the order of Eigen's SSE2 code, so on x86-64 the
/// numbers equal Eigen's to the last bit (elsewhere to rounding; the test
/// compares with Eigen's conversions: tests/test_chain_origin.cpp).
using Rows3 = std::array<double, 9>;

/// The normalised quaternion (w, x, y, z) as a rotation matrix.
inline Rows3 quaternion_rows(double w, double x, double y, double z) noexcept {
  const double n = std::sqrt((x * x + z * z) + (y * y + w * w));
  w /= n; x /= n; y /= n; z /= n;
  const double tx = 2.0 * x, ty = 2.0 * y, tz = 2.0 * z;
  const double twx = tx * w, twy = ty * w, twz = tz * w;
  const double txx = tx * x, txy = ty * x, txz = tz * x;
  const double tyy = ty * y, tyz = tz * y, tzz = tz * z;
  return {1.0 - (tyy + tzz), txy - twz,         txz + twy,
          txy + twz,         1.0 - (txx + tzz), tyz - twx,
          txz - twy,         tyz + twx,         1.0 - (txx + tyy)};
}

/// Rotation by angle about the (normalised) axis (ax, ay, az): Rodrigues.
inline Rows3 axis_angle_rows(double ax, double ay, double az, double angle) noexcept {
  const double n = std::sqrt((ax * ax + ay * ay) + az * az);
  ax /= n; ay /= n; az /= n;
  const double s = std::sin(angle), c = std::cos(angle), c1 = 1.0 - c;
  const double sx = s * ax, sy = s * ay, sz = s * az;
  const double cx = c1 * ax, cy = c1 * ay, cz = c1 * az;
  const double xy = cx * ay, xz = cx * az, yz = cy * az;
  return {cx * ax + c, xy - sz,     xz + sy,
          xy + sz,     cy * ay + c, yz - sx,
          xz - sy,     yz + sx,     cz * az + c};
}

/// Whether R is within tol of orthonormal (|RᵀR − I| elementwise) with det > 0.
inline bool is_rotation(const Rows3& R, double tol) noexcept {
  for (double v : R)
    if (!std::isfinite(v)) return false;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double d = R[a] * R[b] + R[3 + a] * R[3 + b] + R[6 + a] * R[6 + b] - (a == b ? 1.0 : 0.0);
      if (!(std::abs(d) <= tol)) return false;
    }
  const double det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
                     R[2] * (R[3] * R[7] - R[4] * R[6]);
  return det > 0.0;
}

inline bool is_rotation(const Mat3<double>& R, double tol) noexcept {
  Rows3 rows;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rows[std::size_t(3 * r + c)] = R(r, c);
  return is_rotation(rows, tol);
}

/// The rotation nearest a matrix within 1e-6 of one, through its quaternion
/// (the largest of w, x, y, z found first, so the division is well
/// conditioned), then normalised.
inline Rows3 project_rows(const Rows3& R) noexcept {
  const double t = R[0] + R[4] + R[8];
  double w, x, y, z;
  if (t > 0.0) {
    const double r = std::sqrt(t + 1.0), f = 0.5 / r;
    w = 0.5 * r; x = (R[7] - R[5]) * f; y = (R[2] - R[6]) * f; z = (R[3] - R[1]) * f;
  } else {
    int i = 0;
    if (R[4] > R[0]) i = 1;
    if (R[8] > R[4 * i]) i = 2;
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const double r = std::sqrt(R[4 * i] - R[4 * j] - R[4 * k] + 1.0), f = 0.5 / r;
    double q[3];
    q[i] = 0.5 * r;
    w = (R[3 * k + j] - R[3 * j + k]) * f;
    q[j] = (R[3 * j + i] + R[3 * i + j]) * f;
    q[k] = (R[3 * k + i] + R[3 * i + k]) * f;
    x = q[0]; y = q[1]; z = q[2];
  }
  return quaternion_rows(w, x, y, z);
}
}  // namespace detail

template <class G> bool origin_is_valid(const Origin<G>& o) noexcept {
  const std::array<double, 9> v = detail::rotation_values(o);
  const auto finite = [&](std::size_t n) {
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isfinite(v[k])) return false;
    return true;
  };
  const double t[3] = {double(detail::value_of(o.x)), double(detail::value_of(o.y)), double(detail::value_of(o.z))};
  if (!std::isfinite(t[0]) || !std::isfinite(t[1]) || !std::isfinite(t[2])) return false;
  switch (o.form) {
    case RotationForm::rpy:
      return std::isfinite(double(detail::value_of(o.roll))) && std::isfinite(double(detail::value_of(o.pitch))) &&
             std::isfinite(double(detail::value_of(o.yaw)));
    case RotationForm::quaternion:
      return finite(4) && v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3] > 0.0;
    case RotationForm::axis_angle:
      return finite(4) && v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > 0.0;
    case RotationForm::matrix:
      return finite(9) && detail::is_rotation(v, 1e-6);
  }
  return false;
}

/// The rotation of the placement (computed in double, returned in S). A
/// quaternion or axis is normalised; a matrix within 1e-12 of a rotation is
/// used as given, one further off (up to 1e-6) is projected onto a rotation.
template <class S, class G> Mat3<S> origin_rotation(const Origin<G>& o) noexcept {
  Mat3<double> R = Mat3<double>::Identity();
  if (origin_is_valid(o)) {
    const std::array<double, 9> v = detail::rotation_values(o);
    detail::Rows3 rows = v;
    switch (o.form) {
      case RotationForm::rpy:
        R = rpy(double(detail::value_of(o.roll)), double(detail::value_of(o.pitch)), double(detail::value_of(o.yaw)));
        break;
      case RotationForm::quaternion: rows = detail::quaternion_rows(v[0], v[1], v[2], v[3]); break;
      case RotationForm::axis_angle: rows = detail::axis_angle_rows(v[0], v[1], v[2], v[3]); break;
      case RotationForm::matrix:
        if (!detail::is_rotation(rows, 1e-12)) rows = detail::project_rows(rows);
        break;
    }
    if (o.form != RotationForm::rpy)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = rows[std::size_t(3 * r + c)];
  }
  Mat3<S> out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = S(R(r, c));
  return out;
}

/// The translation of the placement.
template <class S, class G> Vec3<S> origin_translation(const Origin<G>& o) noexcept {
  const auto f = [](const G& v) { return S(static_cast<double>(detail::value_of(v))); };
  return Vec3<S>(f(o.x), f(o.y), f(o.z));
}

}  // namespace legkit
