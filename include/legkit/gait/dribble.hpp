// Ortho-dribbling (thesis §7): pushing the ball sideways while walking
// sideways. The feet are offset in x (one forward, one back) so the front
// foot's inner edge pushes the ball; the stance is narrowed (a smaller leg
// spread angle α) so the ball cannot pass between the legs; a P controller
// leans the torso forward over the front foot; the speed limits are lower.
#pragma once

#include "legkit/chain/geometry.hpp"
#include "legkit/core/scalar.hpp"

#include <cmath>
#include <cstdint>

namespace legkit::gait {

template <class Scalar_> struct DribbleParams {
  /// The front foot: the one on the side away from the walking direction
  /// pushes (walking left, the right foot is in front of the ball's path).
  Side front = Side::right;
  /// Front foot this far ahead of its neutral place, the other as far behind,
  /// m (assumed: a ball radius, 30 mm, each; tune on the robot).
  Scalar_ stagger_m = Scalar_(0.03);
  /// Each foot this far inward of its neutral place, m: the smaller spread
  /// angle α (assumed: 5 mm each, leaving a 10 mm gap between the FUmanoid's
  /// 8 cm soles, far less than the 60 mm ball; tune on the robot).
  Scalar_ narrow_m = Scalar_(0.005);
  /// The torso leans over the front foot by this fraction of its offset
  /// (assumed: ½; tune on the robot) ...
  Scalar_ lean_fraction = Scalar_(0.5);
  /// ... through a P controller on the lean with this gain, 1/s (assumed: a
  /// time constant of a quarter second).
  Scalar_ lean_gain_per_s = Scalar_(4);
  /// A swing foot moves to its dribbling offset at most this fast, m/s
  /// (assumed: the 30 mm stagger within one 0.25 s swing).
  Scalar_ offset_rate_m_s = Scalar_(0.15);
  /// The lower speed limits while dribbling (assumed: a quarter of the
  /// walk's; tune on the robot): |vx| m/s, |vy| m/s, |ωz| rad/s.
  Scalar_ max_vx = Scalar_(0.04), max_vy = Scalar_(0.06), max_turn = Scalar_(0.2);

  [[nodiscard]] bool valid() const noexcept {
    using std::isfinite;
    return (front == Side::left || front == Side::right) && isfinite(stagger_m) && std::abs(stagger_m) < Scalar_(0.2) &&
           isfinite(narrow_m) && std::abs(narrow_m) < Scalar_(0.05) && isfinite(lean_fraction) &&
           lean_fraction >= Scalar_(0) && lean_fraction <= Scalar_(1) && isfinite(lean_gain_per_s) &&
           lean_gain_per_s >= Scalar_(0) && lean_gain_per_s < Scalar_(1000) && isfinite(offset_rate_m_s) &&
           offset_rate_m_s > Scalar_(0) && offset_rate_m_s < Scalar_(10) && isfinite(max_vx) && max_vx >= Scalar_(0) &&
           isfinite(max_vy) && max_vy >= Scalar_(0) && isfinite(max_turn) && max_turn >= Scalar_(0);
  }
};

enum class DribbleStatus : std::uint8_t {
  ok,              ///< dribbling (the offsets blend in over the next swings)
  fallen,          ///< a fall is in progress: refused
  invalid_config,  ///< NaN/inf or out-of-range parameters: refused
};

constexpr const char* to_string(DribbleStatus s) noexcept {
  switch (s) {
    case DribbleStatus::ok: return "ok";
    case DribbleStatus::fallen: return "fallen";
    case DribbleStatus::invalid_config: return "invalid configuration";
  }
  return "?";
}

}  // namespace legkit::gait
