// The motions from walking (thesis §7) as the walker serves them: the
// footstep queue and footstep mode, the requests that fill it (exact
// footsteps, the positioning step, a kick's steps) checked against the
// walker's state, and the plan each step boundary takes from it.
#pragma once

#include "legkit/chain/geometry.hpp"
#include "legkit/core/scalar.hpp"
#include "legkit/gait/footstep.hpp"
#include "legkit/gait/kick.hpp"
#include "legkit/gait/odometry.hpp"
#include "legkit/gait/stabilizer.hpp"
#include "legkit/gait/step_plan.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace legkit::gait {

/// What a motion request needs to know of the walker (walker.hpp fills it).
struct MotionGate {
  WalkerState state = WalkerState::standing;
  bool valid = true;            ///< the walker's parameters are valid
  bool stop_requested = false;  ///< the running step ends the walk
};

/// The running step as a kick sees it (walker.hpp fills it).
template <class Scalar_> struct KickGeometry {
  Side swing = Side::left;          ///< the foot that swings now
  Scalar_ length_m = Scalar_(0);    ///< the running plan's step length
  Scalar_ support_x_m = Scalar_(0); ///< the support foot's oscillator offset now, x
  std::array<Odometry<Scalar_>, 2> neutral{};  ///< each sole's pose at its neutral place, torso frame, by Side
};

/// What the queue gives the step that starts at a boundary (MotionQueue::serve).
template <class Scalar_> struct ServedStep {
  bool served = false;        ///< false: the command gives the plan
  StepSource source = StepSource::command;
  StepPlan<Scalar_> plan{};   ///< length, width and turn (zero for a step in place; lift not set)
  std::uint32_t id = 0;       ///< the footstep's id (0 for a step in place)
  bool then_stand = false;    ///< stop after this step (a positioning step)
  bool closes = false;        ///< footstep mode ran dry (EmptyQueue::stand): this step closes to the stance
};

/// The footstep queue of a walker, up to Capacity steps, with footstep mode
/// and the footsteps' ids. The walker forwards its motion requests here and
/// does what they start (walking, the stop) itself. No heap.
template <class Scalar_, std::size_t Capacity = 16> class MotionQueue {
 public:
  using Queue = FootstepQueue<Scalar_, Capacity>;

  /// The plan whose step ends at footstep f (the inverse of Walker::placement()
  /// for oscillators whose feet land at ±s/2, open by 2w and ±φ: the defaults).
  /// Not ok when the plan would need the swing leg to close the feet.
  struct PlanFor {
    StepPlan<Scalar_> plan{};
    bool ok = true;
  };
  [[nodiscard]] static PlanFor plan_for(const Footstep<Scalar_>& f, const FootstepParams<Scalar_>& fp) noexcept {
    PlanFor r;
    const Scalar_ phi = f.yaw_rad / Scalar_(2);  // the feet open by ±φ, the torso's heading stays midway
    r.plan.length_m = f.x_m;                     // the feet land at ±s/2
    Scalar_ w = f.y_m / Scalar_(2);              // the feet open by 2w
    const Scalar_ out = f.swing == Side::left ? w : -w;
    if (out < Scalar_(0)) {
      if (out < -fp.cross_tolerance) r.ok = false;
      w = Scalar_(0);
    }
    r.plan.width_m = w;
    r.plan.turn_rad = phi;
    return r;
  }

  /// Queues one exact step and enters footstep mode (Walker::push_footstep).
  FootstepStatus push(const Footstep<Scalar_>& step, const MotionGate& g, const FootstepParams<Scalar_>& fp) noexcept {
    const FootstepStatus c = check(step, g, fp);
    if (c != FootstepStatus::ok) return c;
    if (!fp.reachable(step)) return FootstepStatus::out_of_reach;
    if (!queue_.push({step, StepSource::footstep, false, next_id_})) return FootstepStatus::queue_full;
    ++next_id_;
    footstep_mode_ = true;
    return FootstepStatus::ok;
  }

  /// A positioning step with the foot nearer the target (y, then yaw, decide;
  /// else next_swing), clamped to the reach; replaces the queue, then the walk
  /// stands (Walker::positioning_step).
  PositioningResult<Scalar_> positioning(const Scalar_& x_m, const Scalar_& y_m, const Scalar_& yaw_rad,
                                         Side next_swing, const MotionGate& g,
                                         const FootstepParams<Scalar_>& fp) noexcept {
    PositioningResult<Scalar_> r;
    const Side side = y_m > Scalar_(0)     ? Side::left
                      : y_m < Scalar_(0)   ? Side::right
                      : yaw_rad > Scalar_(0) ? Side::left
                      : yaw_rad < Scalar_(0) ? Side::right
                                             : next_swing;
    r.step = {side, x_m, y_m, yaw_rad};
    if (g.state == WalkerState::fallen) r.status = FootstepStatus::fallen;
    else if (!g.valid || !fp.valid()) r.status = FootstepStatus::invalid_config;
    else if (!fp.finite(r.step)) r.status = FootstepStatus::nonfinite;
    if (r.status != FootstepStatus::ok) return r;
    bool clamped = false;
    r.step = fp.clamp(r.step, clamped);  // inward parts (legs crossing) become 0
    r.status = check(r.step, g, fp);
    if (r.status != FootstepStatus::ok) return r;
    queue_.clear();
    footstep_mode_ = false;
    queue_.push({r.step, StepSource::positioning, true, next_id_++});
    r.status = clamped ? FootstepStatus::clamped : FootstepStatus::ok;
    return r;
  }

  /// Queues a kick's steps (kick.hpp, Walker::kick): the approach step of the
  /// non-kicking foot, whose length puts the kicking foot's mid-swing at the
  /// ball, and the kick step at FootstepParams::max_forward_m; one step at the
  /// running step's length first if the kicking foot swings next.
  KickResult<Scalar_> kick(const KickRequest<Scalar_>& req, const MotionGate& g, const FootstepParams<Scalar_>& fp,
                           const KickParams<Scalar_>& kp, const KickGeometry<Scalar_>& now) noexcept {
    KickResult<Scalar_> k;
    k.foot = req.foot == KickFoot::left    ? Side::left
             : req.foot == KickFoot::right ? Side::right
             : req.ball_y_m < Scalar_(0)   ? Side::right
                                           : Side::left;
    if (g.state == WalkerState::fallen) return refuse(k, KickStatus::fallen);
    if (!g.valid || !fp.valid() || !kp.valid()) return refuse(k, KickStatus::invalid_config);
    if (!legkit::detail::is_finite(req.ball_x_m) || !legkit::detail::is_finite(req.ball_y_m))
      return refuse(k, KickStatus::nonfinite);
    if (g.state != WalkerState::walking || g.stop_requested) return refuse(k, KickStatus::not_walking);
    if (busy()) return refuse(k, KickStatus::busy);
    const Side kf = k.foot, other = kf == Side::left ? Side::right : Side::left;
    const Odometry<Scalar_>& nk = now.neutral[kf == Side::left ? 0 : 1];
    if (std::abs(req.ball_y_m - nk.y) > kp.lateral_window_m) return refuse(k, KickStatus::lateral);
    // The torso's advance until the kick step's mid-swing, from the oscillators'
    // step ends (a foot lands at +s/2 and leaves at −s/2 of its step's length s).
    const Scalar_ s = legkit::detail::clamp(now.length_m, -fp.max_backward_m, fp.max_forward_m);
    const Scalar_ s_max = fp.max_forward_m;
    Scalar_ ahead = now.support_x_m + now.length_m / Scalar_(2);
    const bool extra = now.swing != kf;  // the kicking foot would swing next: one step first
    if (extra) ahead += s;
    // Approach step a, kick step s_max: the torso advances s/2 + a/2, then
    // a/4 + s_max/4 to mid-swing, where the kicking foot is (s_max − a)/4
    // ahead of its neutral place. Contact there gives a linear equation in a.
    const Scalar_ a =
        Scalar_(2) * (req.ball_x_m - ahead - s / Scalar_(2) - s_max / Scalar_(2) - nk.x - kp.contact_x_m);
    k.approach_m = a;
    if (a > s_max) return refuse(k, KickStatus::too_far);
    if (a < kp.min_approach_m || a < -fp.max_backward_m) return refuse(k, KickStatus::too_close);
    if (extra) queue_.push({{kf, s, Scalar_(0), Scalar_(0)}, StepSource::kick, false, next_id_++});
    queue_.push({{other, a, Scalar_(0), Scalar_(0)}, StepSource::kick, false, next_id_++});
    queue_.push({{kf, s_max, Scalar_(0), Scalar_(0)}, StepSource::kick, false, next_id_++});
    k.steps = extra ? 3u : 2u;
    k.status = KickStatus::accepted;
    return k;
  }

  /// At a step boundary while walking, with `swing` the foot that swings
  /// next: the queue's front step if it is that foot's, else a step in place
  /// (the other foot first, or footstep mode with an empty queue); not served
  /// when the queue is empty outside footstep mode.
  ServedStep<Scalar_> serve(Side swing, const FootstepParams<Scalar_>& fp) noexcept {
    ServedStep<Scalar_> r;
    if (queue_.empty()) {
      if (!footstep_mode_) return r;
      r.served = true;
      r.source = StepSource::in_place;
      if (fp.empty_queue == EmptyQueue::stand) {
        r.closes = true;
        footstep_mode_ = false;
      }
      return r;
    }
    r.served = true;
    const QueuedStep<Scalar_>& q = queue_.front();
    if (q.step.swing != swing) {  // the other foot first: a step in place
      r.source = StepSource::in_place;
      return r;
    }
    r.plan = plan_for(q.step, fp).plan;
    r.source = q.source;
    r.id = q.id;
    r.then_stand = q.then_stand;
    queue_.pop();
    return r;
  }

  /// The plans of up to n steps after the running one, for the weight
  /// shift's landings (walker.hpp): next(plan) for each queued footstep, then
  /// a closing step if the walk stands after them (returns true), else the
  /// running plan for the rest (false; steps in place in footstep mode).
  template <class Next>
  bool coming(const StepPlan<Scalar_>& running, const FootstepParams<Scalar_>& fp, std::size_t n,
              Next&& next) const noexcept {
    std::size_t k = 0;
    if (!busy()) {
      for (; k < n; ++k) next(running);
      return false;
    }
    bool stand = footstep_mode_ && fp.empty_queue == EmptyQueue::stand;
    for (std::size_t i = 0; i < queue_.size() && k < n; ++i, ++k) {
      next(plan_for(queue_.at(i).step, fp).plan);
      stand = stand || queue_.at(i).then_stand;
    }
    if (stand && k < n) {
      next(StepPlan<Scalar_>{});
      return true;
    }
    for (; k < n; ++k) next(footstep_mode_ ? StepPlan<Scalar_>{} : running);
    return false;
  }

  /// Drops every queued step and leaves footstep mode.
  void clear() noexcept {
    queue_.clear();
    footstep_mode_ = false;
  }
  /// The walk stands: footstep mode ends, queued steps stay (a positioning step).
  void end_footstep_mode() noexcept { footstep_mode_ = false; }
  /// Empty, not in footstep mode, ids from 1 again.
  void reset() noexcept {
    clear();
    next_id_ = 1;
  }

  [[nodiscard]] const Queue& footsteps() const noexcept { return queue_; }
  [[nodiscard]] bool footstep_mode() const noexcept { return footstep_mode_; }
  /// Steps queued or footstep mode: the queue gives the next plans.
  [[nodiscard]] bool busy() const noexcept { return !queue_.empty() || footstep_mode_; }

 private:
  /// The checks every footstep request shares.
  static FootstepStatus check(const Footstep<Scalar_>& f, const MotionGate& g,
                              const FootstepParams<Scalar_>& fp) noexcept {
    if (g.state == WalkerState::fallen) return FootstepStatus::fallen;
    if (!g.valid || !fp.valid()) return FootstepStatus::invalid_config;
    if (!fp.finite(f) || (f.swing != Side::left && f.swing != Side::right)) return FootstepStatus::nonfinite;
    if (fp.crosses(f) || !plan_for(f, fp).ok) return FootstepStatus::would_cross;
    return FootstepStatus::ok;
  }
  static KickResult<Scalar_> refuse(KickResult<Scalar_> k, KickStatus s) noexcept {
    k.status = s;
    return k;
  }

  Queue queue_{};
  bool footstep_mode_ = false;
  std::uint32_t next_id_ = 1;  ///< the next accepted footstep's id
};

}  // namespace legkit::gait
