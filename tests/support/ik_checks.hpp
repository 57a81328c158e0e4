// Shared checks of the geometric IK tests: the rotation distance, and the
// brute-force search for the nearest reachable sole position.
#pragma once

#include "legkit/core/pose.hpp"
#include "legkit/core/rotation.hpp"

#include <doctest/doctest.h>

#include <algorithm>

namespace legkit::testing {

/// Angle between two rotations, rad (computed in double).
template <class S> double rot_err(const Mat3<S>& A, const Mat3<S>& B) {
  return rotation_error<double>(A.template cast<double>(), B.template cast<double>()).norm();
}

/// Round-trip tolerances of the geometric IK (issue figures): FK(IK(x)) = x
/// within 1e-9 m / 1e-9 rad in double, 1e-4 in float. Each test keeps its own
/// tolerance on the angles, which depend on the leg's conditioning.
template <class S> struct RoundTripTol;
template <> struct RoundTripTol<double> { static constexpr double pos = 1e-9, rot = 1e-9; };
template <> struct RoundTripTol<float> { static constexpr float pos = 1e-4f, rot = 1e-4f; };

/// The worst errors of FK(IK(x)) = x and IK(FK(q)) = q over a sample.
struct RoundTrip {
  int failures = 0;
  double worst_pos = 0, worst_rot = 0, worst_q = 0;

  /// X: the target, X_ik: FK of the answer; q, q_ik compared only where the
  /// angles are well conditioned (away from the straight leg).
  template <class S, class Q>
  void add(const Pose<S>& X, const Pose<S>& X_ik, const Q& q, const Q& q_ik, bool well_conditioned) {
    worst_pos = std::max(worst_pos, double((X_ik.p - X.p).norm()));
    worst_rot = std::max(worst_rot, rot_err(X_ik.R, X.R));
    if (well_conditioned) worst_q = std::max(worst_q, double((q_ik - q).template lpNorm<Eigen::Infinity>()));
  }

  template <class S> void check(double tol_q) const {
    CHECK(failures == 0);
    CHECK(worst_pos <= RoundTripTol<S>::pos);
    CHECK(worst_rot <= RoundTripTol<S>::rot);
    CHECK(worst_q <= tol_q);
    MESSAGE("worst position ", worst_pos, " m, rotation ", worst_rot, " rad, q ", worst_q, " rad");
  }
};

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
