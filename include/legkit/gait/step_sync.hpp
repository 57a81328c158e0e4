// Step synchronisation (thesis §6.2): the swing foot's impact ends its step —
// on time in the last sync_window of the step, early before it (the step
// runs to its end), late after it (the walker waits, up to max_wait) — and a
// foot whose impacts keep missing counts as a failed contact (not waited for).
#pragma once

#include "legkit/chain/geometry.hpp"
#include "legkit/gait/events.hpp"
#include "legkit/gait/phase_clock.hpp"
#include "legkit/gait/stabilizer.hpp"
#include "legkit/gait/walker_params.hpp"
#include "legkit/sensors/foot_contact.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

namespace legkit::gait {

/// The walker's step timing: the impacts it saw, its wait at a step's end
/// and the feet whose contact failed. The walker owns the clock and the step
/// boundary and hands them in (walker.hpp).
template <class Scalar_> class StepSync {
 public:
  /// What one frame of the running step came to.
  struct Advance {
    bool step_over = false;      ///< the step ended: the walker's step boundary now
    Scalar_ carry = Scalar_(0);  ///< time beyond it, run on in the next step
  };

  /// One frame of dt in the running step: advances the clock, ends the step
  /// at an on-time impact (sync: the contact is sensed and used), waits at
  /// its end for a late one or while `hold` (the stabiliser). Time beyond
  /// the boundary (a frame rarely ends exactly on it, and an impact ends the
  /// step when it happens) runs on in the next step, so the trajectories do
  /// not depend on the frame rate.
  Advance advance(PhaseClock<Scalar_>& clock, double t, const Scalar_& dt, const ContactUpdate<Scalar_>& contact,
                  bool sync, bool hold, const WalkerParams<Scalar_>& params) noexcept {
    const std::size_t sw = index(clock.swing_side());
    const Scalar_ rate = PhaseClock<Scalar_>::tick_rate(params.steps_per_s);
    const Scalar_ end = ticks_per_step<Scalar_>;
    const Scalar_ ticks_before = clock.step_ticks();
    const bool was_at_end = clock.at_end();
    Scalar_ carry = was_at_end ? Scalar_(0) : std::max(Scalar_(0), dt - (end - ticks_before) / rate);
    clock.advance(dt, params.steps_per_s);
    if (!contact.loaded[sw]) swing_lifted_ = true;
    const bool wait = sync && !degraded_[sw];
    if (sync && swing_lifted_ && contact.event[sw].kind == ContactEventKind::touchdown && !was_at_end) {
      // The impact's place in the step, from its interpolated time.
      const Scalar_ since = std::max(Scalar_(0), Scalar_(t - contact.event[sw].time_s));
      const Scalar_ at = std::min(end, std::max(ticks_before, ticks_before + dt * rate - since * rate));
      impact_error_s_ = (at - end) / rate;
      degraded_[sw] = false;  // its contact works again
      if (at >= end * (Scalar_(1) - params.sync_window)) {
        impact_ = ImpactTiming::on_time;
        clock.end_step();
        carry = std::min(dt, since);
      } else {
        impact_ = ImpactTiming::early;
      }
    }
    if (!clock.at_end()) return {};
    if (wait && (!contact.loaded[sw] || hold)) {
      timing_.waited_s = timing_.waiting ? timing_.waited_s + dt - carry : carry;
      timing_.waiting = true;
      if (timing_.waited_s < params.max_wait / params.steps_per_s) return {};  // late: keep waiting
      impact_ = ImpactTiming::missed;
      impact_error_s_ = timing_.waited_s;
      carry = Scalar_(0);
    } else if (timing_.waiting) {
      impact_ = ImpactTiming::late;
      degraded_[sw] = false;
      impact_error_s_ = timing_.waited_s + dt;
      carry = Scalar_(0);
    } else if (!sync) {
      impact_ = ImpactTiming::none;
      impact_error_s_ = Scalar_(0);
    }
    return {true, carry};
  }

  /// At the step boundary, the foot `swung` down: the step's timing becomes
  /// the last one; after missed_to_degrade missed impacts in a row (0: never)
  /// the foot's contact counts as failed.
  void complete(Side swung, std::uint32_t missed_to_degrade) noexcept {
    std::uint32_t& missed = missed_[index(swung)];
    missed = impact_ == ImpactTiming::missed ? missed + 1 : 0;
    if (missed >= missed_to_degrade && missed_to_degrade > 0) degraded_[index(swung)] = true;
    timing_.last = impact_;
    timing_.last_error_s = impact_error_s_;
    timing_.last_side = swung;
    timing_.waiting = false;
    timing_.waited_s = Scalar_(0);
    impact_ = ImpactTiming::none;
    impact_error_s_ = Scalar_(0);
    swing_lifted_ = false;
  }

  /// A walk begins: no timing, the swing foot not yet lifted.
  void begin() noexcept {
    timing_ = {};
    swing_lifted_ = false;
  }
  /// begin(), no impact measured in the running step, and every foot's
  /// contact trusted again.
  void reset() noexcept {
    begin();
    impact_ = ImpactTiming::none;
    impact_error_s_ = Scalar_(0);
    missed_ = {};
    degraded_ = {};
  }

  [[nodiscard]] const StepTiming<Scalar_>& timing() const noexcept { return timing_; }
  /// By Side: the foot's impacts missed repeatedly, not waited for.
  [[nodiscard]] const std::array<bool, 2>& degraded() const noexcept { return degraded_; }

 private:
  static constexpr std::size_t index(Side s) noexcept { return s == Side::left ? 0 : 1; }

  StepTiming<Scalar_> timing_{};
  ImpactTiming impact_ = ImpactTiming::none;
  Scalar_ impact_error_s_ = Scalar_(0);
  bool swing_lifted_ = false;
  std::array<std::uint32_t, 2> missed_{};
  std::array<bool, 2> degraded_{};
};

}  // namespace legkit::gait
