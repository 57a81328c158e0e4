// Kick while walking (thesis §7): the walker never stops; two exact steps —
// first the non-kicking foot steps beside the ball, then the kicking foot
// gets a full swing at the maximum step length and meets the ball near
// mid-swing, where it moves fastest. The request and its reasons for refusal.
#pragma once

#include "legkit/chain/geometry.hpp"
#include "legkit/core/scalar.hpp"

#include <cmath>
#include <cstdint>

namespace legkit::gait {

/// Which foot kicks.
enum class KickFoot : std::uint8_t { nearer, left, right };

/// The ball's centre relative to the robot now (torso frame, REP-103, on the
/// ground plane: x forward, y left, m) and the foot to kick with.
template <class Scalar_> struct KickRequest {
  Scalar_ ball_x_m = Scalar_(0);
  Scalar_ ball_y_m = Scalar_(0);
  KickFoot foot = KickFoot::nearer;
};

enum class KickStatus : std::uint8_t {
  accepted,        ///< the kick's steps are queued
  too_far,         ///< the ball is beyond the two steps' reach: walk closer and ask again
  too_close,       ///< the ball is nearer than the shortest approach step reaches
  lateral,         ///< the ball is not in front of the kicking foot
  not_walking,     ///< standing, in the slow start or stopping: a kick is made from walking
  busy,            ///< footsteps (or a kick) are queued
  fallen,          ///< a fall is in progress
  nonfinite,       ///< NaN/inf ball position
  invalid_config,  ///< invalid walker, footstep or kick parameters
};

constexpr const char* to_string(KickStatus s) noexcept {
  switch (s) {
    case KickStatus::accepted: return "accepted";
    case KickStatus::too_far: return "ball too far";
    case KickStatus::too_close: return "ball too close";
    case KickStatus::lateral: return "ball not in front of the foot";
    case KickStatus::not_walking: return "not walking";
    case KickStatus::busy: return "footsteps queued";
    case KickStatus::fallen: return "fallen";
    case KickStatus::nonfinite: return "non-finite input";
    case KickStatus::invalid_config: return "invalid configuration";
  }
  return "?";
}

/// The kick's geometry. The kick step's length is FootstepParams::max_forward_m.
template <class Scalar_> struct KickParams {
  /// The ball centre's distance ahead of the kicking sole's centre at contact,
  /// m: half the FUmanoid's 13 cm sole (robots/fumanoid.hpp, assumed) plus the
  /// 30 mm ball radius (thesis §6.5: a 60 mm ball). Other robots: set theirs.
  Scalar_ contact_x_m = Scalar_(0.065 + 0.03);
  /// Largest sideways distance of the ball's centre from the kicking foot's
  /// neutral line, m (assumed: half the FUmanoid's 8 cm sole; tune on the robot).
  Scalar_ lateral_window_m = Scalar_(0.04);
  /// The approach step (the non-kicking foot's) is at least this long, m
  /// (assumed: 0, no step backward inside a kick).
  Scalar_ min_approach_m = Scalar_(0);

  [[nodiscard]] bool valid() const noexcept {
    using std::isfinite;
    return isfinite(contact_x_m) && std::abs(contact_x_m) < Scalar_(1) && isfinite(lateral_window_m) &&
           lateral_window_m >= Scalar_(0) && lateral_window_m < Scalar_(1) && isfinite(min_approach_m) &&
           std::abs(min_approach_m) < Scalar_(1);
  }
};

/// What kick() decided.
template <class Scalar_> struct KickResult {
  KickStatus status = KickStatus::not_walking;
  Side foot = Side::left;               ///< the kicking foot
  Scalar_ approach_m = Scalar_(0);      ///< the approach step's length (accepted, too_far, too_close)
  std::uint32_t steps = 0;              ///< queued steps (2, or 3 with a step to get onto the right foot)
  [[nodiscard]] bool accepted() const noexcept { return status == KickStatus::accepted; }
};

}  // namespace legkit::gait
