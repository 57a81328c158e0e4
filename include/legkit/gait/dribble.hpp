// Ortho-dribbling (thesis §7): pushing the ball sideways while walking
// sideways. The feet are offset in x (one forward, one back) so the front
// foot's inner edge pushes the ball; the stance is narrowed (a smaller leg
// spread angle α) so the ball cannot pass between the legs; a P controller
// leans the torso forward over the front foot; the speed limits are lower.
#pragma once

#include "legkit/chain/geometry.hpp"
#include "legkit/core/scalar.hpp"
#include "legkit/filter/walk_command.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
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

/// Ortho-dribbling in the walker (walker.hpp forwards dribble(),
/// stop_dribble(), dribbling()): the feet's offsets from their neutral places
/// and the torso's lean, blending in while dribbling and out after it.
template <class Scalar_> class Dribbling {
 public:
  /// A foot's offset from its neutral place, m (torso frame).
  struct Offset {
    Scalar_ x = Scalar_(0), y = Scalar_(0);
  };

  /// Dribble with p from now on (again: new parameters); refused while fallen.
  DribbleStatus start(const DribbleParams<Scalar_>& p, bool fallen) noexcept {
    if (fallen) return DribbleStatus::fallen;
    if (!p.valid()) return DribbleStatus::invalid_config;
    params_ = p;
    active_ = true;
    return DribbleStatus::ok;
  }
  /// Back to the normal stance: the offsets blend out over the next swings.
  void stop() noexcept { active_ = false; }
  [[nodiscard]] bool active() const noexcept { return active_; }
  /// Not dribbling, no offsets, no lean (the last parameters stay).
  void reset() noexcept {
    active_ = false;
    offset_ = {};
    lean_ = Scalar_(0);
  }

  /// The dribbling speed limits on a limited command c (|vx|, |vy|, |ωz|);
  /// true if they changed it.
  bool limit(WalkCommand<Scalar_>& c) const noexcept {
    bool clipped = false;
    if (!active_) return clipped;
    const Scalar_ lim[3] = {params_.max_vx, params_.max_vy, params_.max_turn};
    for (int i = 0; i < 3; ++i) {
      const Scalar_ v = legkit::detail::clamp(c(i), -lim[i], lim[i]);
      clipped = clipped || v != c(i);
      c(i) = v;
    }
    return clipped;
  }

  /// One frame: only the swing foot moves toward its place (a foot on the
  /// ground does not slide), at most offset_rate_m_s; the lean follows
  /// lean_fraction of the front foot's offset through a P controller.
  void update(const Scalar_& dt, bool walking, Side swing) noexcept {
    const DribbleParams<Scalar_>& d = params_;
    const Scalar_ front_x = offset_[index(d.front)].x;
    const Scalar_ lean_target = active_ ? d.lean_fraction * front_x : Scalar_(0);
    const Scalar_ a = std::min(Scalar_(1), d.lean_gain_per_s * dt);
    lean_ += a * (lean_target - lean_);
    if (!walking) return;
    const Scalar_ in = swing == Side::left ? Scalar_(-1) : Scalar_(1);  // inward: −y for the left foot
    const Scalar_ tx = active_ ? (swing == d.front ? d.stagger_m : -d.stagger_m) : Scalar_(0);
    const Scalar_ ty = active_ ? in * d.narrow_m : Scalar_(0);
    const Scalar_ step = d.offset_rate_m_s * dt;
    Offset& o = offset_[index(swing)];
    o.x += legkit::detail::clamp(tx - o.x, -step, step);
    o.y += legkit::detail::clamp(ty - o.y, -step, step);
  }

  [[nodiscard]] const Offset& offset(Side s) const noexcept { return offset_[index(s)]; }
  /// The torso's lean forward, m (added to the weight shift's x).
  [[nodiscard]] const Scalar_& lean() const noexcept { return lean_; }

 private:
  static constexpr std::size_t index(Side s) noexcept { return s == Side::left ? 0 : 1; }

  bool active_ = false;
  DribbleParams<Scalar_> params_{};
  std::array<Offset, 2> offset_{};
  Scalar_ lean_ = Scalar_(0);
};

}  // namespace legkit::gait
