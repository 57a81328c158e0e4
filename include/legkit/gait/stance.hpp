// The standing stance's one search, shared by the robot adaptors: move both
// soles along x (torso frame) until the whole-robot CoM lies over their
// midpoint (static balance, thesis §3.2), or a given distance ahead of it
// (feet that reach further forward than back).
#pragma once

#include <cmath>

namespace legkit::gait {

/// Fixed-point iteration on the soles' x offset. `com_error(x)` places both
/// soles at offset x (IK of both legs), computes the CoM and returns CoM.x −
/// (soles' midpoint.x + ahead), m. Returns the offset at which com_error was
/// called last (the caller's soles are placed there); at most
/// `max_iterations` + 1 calls (the error shrinks by about the ratio of leg
/// to total mass per call, well below 1 for a humanoid). Not a frame call:
/// run at construction.
template <class Scalar_, class ComError>
Scalar_ centre_soles_under_com(ComError&& com_error, int max_iterations = 20, Scalar_ tolerance_m = Scalar_(1e-9)) {
  Scalar_ x = Scalar_(0);
  for (int it = 0; it < max_iterations; ++it) {
    const Scalar_ e = com_error(x);
    if (!std::isfinite(e) || std::abs(e) < tolerance_m) return x;  // done, or a leg IK failed: keep x
    x += e;
  }
  com_error(x);  // the soles (the caller's state) at the offset returned
  return x;
}

}  // namespace legkit::gait
