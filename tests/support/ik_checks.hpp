// Shared checks of the geometric IK tests: the rotation distance, and the
// brute-force search for the nearest reachable sole position.
#pragma once

#include "legkit/core/pose.hpp"
#include "legkit/core/rotation.hpp"

#include <algorithm>

namespace legkit::testing {

/// Angle between two rotations, rad (computed in double).
template <class S> double rot_err(const Mat3<S>& A, const Mat3<S>& B) {
  return rotation_error<double>(A.template cast<double>(), B.template cast<double>()).norm();
}

/// The distance from X.p to the nearest position, on a (2n+1)^3 grid of
/// spacing h around it with X's orientation, for which reachable(pose) holds.
template <class Reachable>
double brute_force_nearest_distance(const Pose<double>& X, double h, int n, Reachable reachable) {
  double best = 1e9;
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b)
      for (int c = -n; c <= n; ++c) {
        const Pose<double> Y{X.R, X.p + h * Vec3<double>(a, b, c)};
        if (reachable(Y)) best = std::min(best, (Y.p - X.p).norm());
      }
  return best;
}

}  // namespace legkit::testing
