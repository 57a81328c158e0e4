// Footsteps (thesis §7): one step given explicitly instead of from the walk
// command — by an external footstep planner, by a positioning step or by a
// kick — and a fixed-capacity queue of them that the walker serves in order,
// one per step, bypassing the input filter and the speed limiter.
#pragma once

#include "legkit/chain/geometry.hpp"
#include "legkit/core/scalar.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace legkit::gait {

/// One step: the swing foot's landing pose relative to the support foot,
/// minus the neutral spacing of the feet (so {side, 0, 0, 0} is a step in
/// place); x and y in the frame midway between the two soles' yaws (the
/// robot's heading when the step lands, REP-103), yaw the soles' difference. y and yaw may only open the feet
/// (y ≥ 0 and yaw ≥ 0 for a left swing, ≤ 0 for a right one): the legs never
/// cross and the toes never turn in against each other.
template <class Scalar_> struct Footstep {
  Side swing = Side::left;
  Scalar_ x_m = Scalar_(0);     ///< forward
  Scalar_ y_m = Scalar_(0);     ///< sideways (+ left), outward only
  Scalar_ yaw_rad = Scalar_(0); ///< + counter-clockwise, outward only
};

/// Where a step's plan came from (reported with every step_completed event).
enum class StepSource : std::uint8_t {
  command,      ///< the filtered, limited walk command (or the slow start / closing step)
  footstep,     ///< the queue, from push_footstep()
  positioning,  ///< a positioning step
  kick,         ///< one of a kick's steps
  in_place,     ///< a step in place the walker inserted (the queued step needs the other foot, or the queue ran empty)
};

constexpr const char* to_string(StepSource s) noexcept {
  switch (s) {
    case StepSource::command: return "command";
    case StepSource::footstep: return "footstep";
    case StepSource::positioning: return "positioning";
    case StepSource::kick: return "kick";
    case StepSource::in_place: return "in place";
  }
  return "?";
}

/// Why a footstep or a positioning step was not taken as given.
enum class FootstepStatus : std::uint8_t {
  ok,              ///< queued as given
  clamped,         ///< positioning step: queued, clamped to the reach (the step says where)
  nonfinite,       ///< NaN/inf: refused
  out_of_reach,    ///< beyond FootstepParams' reach: refused (push_footstep)
  would_cross,     ///< y or yaw closes the feet (the legs would cross): refused
  queue_full,      ///< no room: refused
  fallen,          ///< a fall is in progress: refused
  invalid_config,  ///< the walker's or the footstep parameters are invalid: refused
};

constexpr const char* to_string(FootstepStatus s) noexcept {
  switch (s) {
    case FootstepStatus::ok: return "ok";
    case FootstepStatus::clamped: return "clamped to reach";
    case FootstepStatus::nonfinite: return "non-finite";
    case FootstepStatus::out_of_reach: return "out of reach";
    case FootstepStatus::would_cross: return "legs would cross";
    case FootstepStatus::queue_full: return "queue full";
    case FootstepStatus::fallen: return "fallen";
    case FootstepStatus::invalid_config: return "invalid configuration";
  }
  return "?";
}

/// What an empty footstep queue means at a step boundary in footstep mode.
enum class EmptyQueue : std::uint8_t { stand, step_in_place };

/// The footsteps' reach and the footstep mode's behaviour.
template <class Scalar_> struct FootstepParams {
  /// Longest step forward, m: the thesis' maximum step length of about 10 cm
  /// on the FUmanoid (§7, kick); the kick's steps use it.
  Scalar_ max_forward_m = Scalar_(0.10);
  /// Longest step backward, m (assumed: half the forward reach; tune on the robot).
  Scalar_ max_backward_m = Scalar_(0.05);
  /// Widest outward step beyond the neutral spacing, m (assumed; tune on the robot).
  Scalar_ max_outward_m = Scalar_(0.05);
  /// Largest outward turn of a step, rad (assumed 20°; tune on the robot).
  Scalar_ max_turn_rad = Scalar_(0.35);
  /// A y or yaw this far inward counts as zero, not as crossing (rounding).
  Scalar_ cross_tolerance = Scalar_(1e-4);
  /// Footstep mode with an empty queue at a step boundary (assumed: stand).
  EmptyQueue empty_queue = EmptyQueue::stand;

  [[nodiscard]] bool valid() const noexcept {
    using std::isfinite;
    return isfinite(max_forward_m) && max_forward_m >= Scalar_(0) && max_forward_m < Scalar_(1) &&
           isfinite(max_backward_m) && max_backward_m >= Scalar_(0) && max_backward_m < Scalar_(1) &&
           isfinite(max_outward_m) && max_outward_m >= Scalar_(0) && max_outward_m < Scalar_(1) &&
           isfinite(max_turn_rad) && max_turn_rad >= Scalar_(0) && max_turn_rad < Scalar_(1.6) &&
           isfinite(cross_tolerance) && cross_tolerance >= Scalar_(0) && cross_tolerance < Scalar_(0.01);
  }

  /// The step's outward components (y, yaw as seen from its swing side: + opens the feet).
  [[nodiscard]] static Scalar_ outward(Side s, const Scalar_& v) noexcept { return s == Side::left ? v : -v; }

  [[nodiscard]] bool finite(const Footstep<Scalar_>& f) const noexcept {
    return legkit::detail::is_finite(f.x_m) && legkit::detail::is_finite(f.y_m) && legkit::detail::is_finite(f.yaw_rad);
  }
  [[nodiscard]] bool crosses(const Footstep<Scalar_>& f) const noexcept {
    return outward(f.swing, f.y_m) < -cross_tolerance || outward(f.swing, f.yaw_rad) < -cross_tolerance;
  }
  [[nodiscard]] bool reachable(const Footstep<Scalar_>& f) const noexcept {
    return f.x_m <= max_forward_m && f.x_m >= -max_backward_m && outward(f.swing, f.y_m) <= max_outward_m &&
           outward(f.swing, f.yaw_rad) <= max_turn_rad;
  }
  /// f clamped into the reach, inward parts set to zero; `clamped` says whether anything changed.
  [[nodiscard]] Footstep<Scalar_> clamp(const Footstep<Scalar_>& f, bool& clamped) const noexcept {
    Footstep<Scalar_> c = f;
    const Scalar_ sg = f.swing == Side::left ? Scalar_(1) : Scalar_(-1);
    c.x_m = legkit::detail::clamp(f.x_m, -max_backward_m, max_forward_m);
    c.y_m = sg * legkit::detail::clamp(outward(f.swing, f.y_m), Scalar_(0), max_outward_m);
    c.yaw_rad = sg * legkit::detail::clamp(outward(f.swing, f.yaw_rad), Scalar_(0), max_turn_rad);
    const Scalar_ e = cross_tolerance;
    clamped = std::abs(c.x_m - f.x_m) > e || std::abs(c.y_m - f.y_m) > e || std::abs(c.yaw_rad - f.yaw_rad) > e;
    return c;
  }
};

/// A queued step: the footstep and where it came from.
template <class Scalar_> struct QueuedStep {
  Footstep<Scalar_> step{};
  StepSource source = StepSource::footstep;
  bool then_stand = false;  ///< stop after this step (positioning step)
  std::uint32_t id = 0;     ///< counts the walker's accepted footsteps from 1
};

/// What positioning_step() decided: the status and the step it queued
/// (clamped into the reach when the status says so).
template <class Scalar_> struct PositioningResult {
  FootstepStatus status = FootstepStatus::ok;
  Footstep<Scalar_> step{};
  [[nodiscard]] bool accepted() const noexcept {
    return status == FootstepStatus::ok || status == FootstepStatus::clamped;
  }
};

/// A ring buffer of up to Capacity steps; no heap.
template <class Scalar_, std::size_t Capacity = 16> class FootstepQueue {
 public:
  using Entry = QueuedStep<Scalar_>;
  bool push(const Entry& e) noexcept {
    if (size_ == Capacity) return false;
    items_[(head_ + size_) % Capacity] = e;
    ++size_;
    return true;
  }
  /// The front entry; only valid when !empty().
  [[nodiscard]] const Entry& front() const noexcept { return items_[head_]; }
  /// The i-th entry from the front; only valid when i < size().
  [[nodiscard]] const Entry& at(std::size_t i) const noexcept { return items_[(head_ + i) % Capacity]; }
  void pop() noexcept {
    if (size_ == 0) return;
    head_ = (head_ + 1) % Capacity;
    --size_;
  }
  void clear() noexcept { head_ = size_ = 0; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  static constexpr std::size_t capacity() noexcept { return Capacity; }

 private:
  std::array<Entry, Capacity> items_{};
  std::size_t head_ = 0, size_ = 0;
};

}  // namespace legkit::gait
