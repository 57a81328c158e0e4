// What the hand-written baselines (handwritten_fumanoid.hpp, handwritten_op3.hpp)
// share: the two columns an elementary rotation changes, and a vector turned
// about y. Straight-line code written for one robot: the limit a team could
// reach by hand, against which bench_chain.cpp shows legkit's figures.
#pragma once

#include "legkit/core/scalar.hpp"

#include <cmath>

namespace legkit::bench {

/// cos and sin of one angle, computed together.
template <class S> struct CosSin {
  S c{}, s{};
  CosSin() = default;
  explicit CosSin(S angle) noexcept : c(std::cos(angle)), s(std::sin(angle)) {}
};

/// Columns a, b of R·Rot(angle) about the third axis (a, b the two that
/// turn, in cyclic order): a' = c·a + s·b, b' = c·b − s·a.
template <class S> void turn(const Vec3<S>& a, const Vec3<S>& b, const CosSin<S>& t, Vec3<S>& a_out,
                             Vec3<S>& b_out) noexcept {
  a_out = t.c * a + t.s * b;
  b_out = t.c * b - t.s * a;
}

/// Ry(angle)·v.
template <class S> Vec3<S> about_y(const Vec3<S>& v, const CosSin<S>& t) noexcept {
  return Vec3<S>(t.c * v.x() + t.s * v.z(), v.y(), t.c * v.z() - t.s * v.x());
}

}  // namespace legkit::bench
