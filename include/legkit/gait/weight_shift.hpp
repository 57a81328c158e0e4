// Lateral weight shift: the torso's sideways sway that puts the robot's
// weight over the support foot so the swing foot can leave the ground (thesis
// §6.2–6.3: the robot rocks from foot to foot). Two models: a sine of the
// phase, and the periodic solution of the linear inverted pendulum for a ZMP
// on the support foot (thesis §6.3.2, Kajita et al. 2003).
#pragma once

#include "legkit/core/scalar.hpp"
#include "legkit/gait/phase_clock.hpp"
#include "legkit/gait/step_plan.hpp"

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>

namespace legkit::gait {

/// What a weight-shift policy sees each frame.
template <class Scalar_> struct WeightShiftInput {
  LegPhase<Scalar_> left{}, right{};
  Side swing = Side::left;
  Scalar_ step_progress = Scalar_(0);       ///< [0, 1] through the current step
  Scalar_ steps_per_s = Scalar_(4);
  Scalar_ half_stance_width_m = Scalar_(0);  ///< a sole's neutral distance from the torso's centre line
  Scalar_ com_height_m = Scalar_(0);
  Scalar_ scale = Scalar_(1);                ///< 0..1: the slow start's ramp (thesis §7)
  StepPlan<Scalar_> plan{};
  /// Only for policies that declare `static constexpr bool wants_footsteps`
  /// (others get zeros, at no cost): the frame time, the support sole's place
  /// in the torso frame (x, y, without the shift), and where the coming steps
  /// put the support sole, relative to the current one (x, y, yaw ignored):
  /// landing[0] the current swing foot's landing, then each queued footstep
  /// (footstep mode) or the running plan repeated.
  static constexpr std::size_t max_landings = 8;
  Scalar_ dt_s = Scalar_(0);
  Vec<Scalar_, 2> support_sole = Vec<Scalar_, 2>::Zero();
  std::array<Vec<Scalar_, 2>, max_landings> landing{};
  std::size_t n_landing = 0;
  /// The walk stops after the last landing: both feet down, the ZMP between them.
  bool stops = false;
};

/// A type W models WeightShift if `w.shift(in)` (noexcept; may keep state)
/// returns the torso's offset (x, y) over the ground from its neutral place
/// between the feet, m, and `w.reset()` restores its start state. The offset
/// must be 0 at step boundaries when the scale changes there (the walker
/// changes scale only at boundaries), and finite for every input.
template <class W>
concept WeightShift = requires(W w, const WeightShiftInput<typename W::Scalar>& in) {
  typename W::Scalar;
  { w.shift(in) } noexcept -> std::same_as<Vec<typename W::Scalar, 2>>;
  { w.reset() } noexcept;
};

/// y = ∓A·sin(π·u) over each step, towards the support foot (the thesis'
/// rocking as an explicit sway). A: assumed, tune on the robot.
template <class Scalar_> struct SineSway {
  using Scalar = Scalar_;
  Scalar amplitude_m = Scalar(0.01);

  Vec<Scalar, 2> shift(const WeightShiftInput<Scalar>& in) const noexcept {
    using std::sin;
    const Scalar toward = in.swing == Side::left ? Scalar(-1) : Scalar(1);  // the support foot's side
    return {Scalar(0), toward * in.scale * amplitude_m * sin(pi_v<Scalar> * in.step_progress)};
  }
  void reset() noexcept {}
};

/// The torso follows the periodic LIPM solution for a ZMP held on the support
/// foot's centre, ±d, switching at the step boundaries: in a step of period T,
/// τ ∈ [0, T], y(τ) = ±d·(1 − cosh((τ − T/2)/T_c)/cosh(T/(2T_c))), T_c = √(z_c/g).
/// It crosses the centre line at each boundary with the velocity the next
/// step needs; the sway's size follows from the robot (d, z_c, T), nothing to
/// tune but `gain`, the torso-to-CoM ratio (the torso carries only part of the
/// mass: assumed 1, tune on the robot).
template <class Scalar_> struct LipmSway {
  using Scalar = Scalar_;
  Scalar gain = Scalar(1);

  Vec<Scalar, 2> shift(const WeightShiftInput<Scalar>& in) const noexcept {
    using std::cosh; using std::sqrt;
    if (!(in.com_height_m > Scalar(0)) || !(in.steps_per_s > Scalar(0))) return Vec<Scalar, 2>::Zero();
    const Scalar Tc = sqrt(in.com_height_m / gravity_v<Scalar>), T = Scalar(1) / in.steps_per_s;
    const Scalar tau = in.step_progress * T;
    const Scalar y = in.half_stance_width_m * (Scalar(1) - cosh((tau - T / Scalar(2)) / Tc) / cosh(T / (Scalar(2) * Tc)));
    const Scalar toward = in.swing == Side::left ? Scalar(-1) : Scalar(1);
    const Vec<Scalar, 2> out(Scalar(0), toward * in.scale * gain * y);
    return legkit::detail::all_finite(out) ? out : Vec<Scalar, 2>::Zero();
  }
  void reset() noexcept {}
};

static_assert(WeightShift<SineSway<double>>);
static_assert(WeightShift<LipmSway<float>>);

}  // namespace legkit::gait
