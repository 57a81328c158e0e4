// The 3-D walk command (forward, sideways, turn) that the behaviour sends and
// the input filters and speed limiters of thesis §6.4
// operate on.
#pragma once

#include <Eigen/Core>

namespace legkit {

/// Walk command in the robot's base frame, REP-103, walker units (SI):
///   (0) vx: forward velocity, m/s (+ forward)
///   (1) vy: sideways velocity, m/s (+ left)
///   (2) wz: turn rate about z, rad/s (+ counter-clockwise seen from above)
/// The walker turns it into step length, width and turn angle per step.
template <class Scalar_>
using WalkCommand = Eigen::Matrix<Scalar_, 3, 1>;

/// Indices into a WalkCommand.
namespace walk_axis {
inline constexpr Eigen::Index forward = 0;
inline constexpr Eigen::Index sideways = 1;
inline constexpr Eigen::Index turn = 2;
}  // namespace walk_axis

}  // namespace legkit
