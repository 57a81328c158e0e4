// The Paden-Kahan subproblems (Murray, Li, Sastry, "A Mathematical
// Introduction to Robotic Manipulation", 1994, §3.3) and the meeting point of
// joint axes: the pieces the six-revolute leg IK (leg_ik_six_dof.hpp) is
// solved with.
#pragma once

#include "legkit/core/scalar.hpp"

#include <array>
#include <cmath>

namespace legkit::detail {

/// Rotation about the unit axis w by the angle of cosine c and sine s (Rodrigues).
template <class S> Mat3<S> axis_rotation(const Vec3<S>& w, const S& c, const S& s) noexcept {
  const S v = S(1) - c;
  Mat3<S> R;
  R << c + w.x() * w.x() * v, w.x() * w.y() * v - w.z() * s, w.x() * w.z() * v + w.y() * s,
      w.y() * w.x() * v + w.z() * s, c + w.y() * w.y() * v, w.y() * w.z() * v - w.x() * s,
      w.z() * w.x() * v - w.y() * s, w.z() * w.y() * v + w.x() * s, c + w.z() * w.z() * v;
  return R;
}

/// An angle with its cosine and sine (one atan2, no further trigonometry).
template <class S> struct Turn {
  S angle{}, c{1}, s{};
};

/// Paden-Kahan 1: the turn about unit w (through the origin) taking u onto v
/// (their components normal to w).
template <class S> Turn<S> pk_rotate_onto(const Vec3<S>& w, const Vec3<S>& u, const Vec3<S>& v) noexcept {
  using std::atan2; using std::sqrt;
  const Vec3<S> un = u - w * w.dot(u), vn = v - w * w.dot(v);
  const S y = w.dot(un.cross(vn)), x = un.dot(vn), r = sqrt(x * x + y * y);
  Turn<S> t;
  t.angle = atan2(y, x);
  if (r > S(0)) {
    t.c = x / r;
    t.s = y / r;
  }
  return t;
}

/// Paden-Kahan 2: turns (t1, t2) with Rot(w1, t1)·Rot(w2, t2)·u = v, axes
/// through the origin and not parallel; both branches (sign ±), or only
/// branch `only` (0 or 1; the other's entries are left as they are). Returns
/// false if |u| ≠ |v| so far that no solution exists; a small miss (rounding,
/// or an idealised chain) is closed by the nearest intermediate vector.
template <class S>
bool pk_two_rotations(const Vec3<S>& w1, const Vec3<S>& w2, const Vec3<S>& u, const Vec3<S>& v, S slack,
                      std::array<Turn<S>, 2>& t1, std::array<Turn<S>, 2>& t2, int only = -1) noexcept {
  using std::sqrt;
  const S a = w1.dot(w2), den = a * a - S(1);
  const Vec3<S> n = w1.cross(w2);
  const S n2 = n.squaredNorm();
  if (!(n2 > S(0))) return false;
  const S alpha = (a * w2.dot(u) - w1.dot(v)) / den;
  const S beta = (a * w1.dot(v) - w2.dot(u)) / den;
  S g2 = (u.squaredNorm() - alpha * alpha - beta * beta - S(2) * alpha * beta * a) / n2;
  if (g2 < S(0)) {
    if (g2 < -slack) return false;
    g2 = S(0);
  }
  const S g = sqrt(g2);
  for (int b = 0; b < 2; ++b) {
    if (only >= 0 && b != only) continue;
    const Vec3<S> c = alpha * w1 + beta * w2 + (b == 0 ? g : -g) * n;
    t2[static_cast<std::size_t>(b)] = pk_rotate_onto(w2, u, c);
    t1[static_cast<std::size_t>(b)] = pk_rotate_onto(w1, c, v);
  }
  return true;
}

/// The point nearest (least squares) to the lines (p_i, w_i), and its largest
/// distance to one of them.
template <class S, std::size_t N>
Vec3<S> nearest_point(const std::array<Vec3<S>, N>& p, const std::array<Vec3<S>, N>& w, S& miss) noexcept {
  Mat3<S> A = Mat3<S>::Zero();
  Vec3<S> b = Vec3<S>::Zero();
  for (std::size_t i = 0; i < N; ++i) {
    const Mat3<S> P = Mat3<S>::Identity() - w[i] * w[i].transpose();
    A += P;
    b += P * p[i];
  }
  const Vec3<S> x = A.ldlt().solve(b);
  miss = S(0);
  for (std::size_t i = 0; i < N; ++i) {
    const Vec3<S> d = x - p[i];
    const S dist = (d - w[i] * w[i].dot(d)).norm();
    miss = dist > miss ? dist : miss;
  }
  return x;
}

}  // namespace legkit::detail
