// The stabiliser slot of the walker (thesis §6.5): a policy that reads the
// frame's sensors, foot contact and step timing and corrects the torso and
// foot targets before the leg IK and the hip, ankle and arm joints after it.
// NoStabilizer is the do-nothing model; legkit/stabilize/ holds the thesis'.
#pragma once

#include "legkit/chain/geometry.hpp"
#include "legkit/gait/events.hpp"
#include "legkit/gait/phase_clock.hpp"
#include "legkit/gait/step_plan.hpp"
#include "legkit/gait/walker_robot.hpp"
#include "legkit/sensors/foot_contact.hpp"
#include "legkit/sensors/readings.hpp"

#include <array>
#include <concepts>

namespace legkit::gait {

/// The walker's mode (WalkerFrame::state).
enum class WalkerState : std::uint8_t {
  standing,  ///< double-support stance, clock halted
  starting,  ///< slow start: stepping in place while the step height ramps up (thesis §7)
  walking,
  stopping,  ///< finishing the current step, then a closing step to the stance
  fallen,    ///< the fall detector fired: targets held, no more steps until reset()
};

constexpr const char* to_string(WalkerState s) noexcept {
  switch (s) {
    case WalkerState::standing: return "standing";
    case WalkerState::starting: return "starting";
    case WalkerState::walking: return "walking";
    case WalkerState::stopping: return "stopping";
    case WalkerState::fallen: return "fallen";
  }
  return "?";
}

/// Step timing as the synchronisation saw it (thesis §6.2).
template <class Scalar_> struct StepTiming {
  ImpactTiming last = ImpactTiming::none;  ///< of the last completed step
  Scalar_ last_error_s = Scalar_(0);        ///< its impact time − planned end (< 0 early, > 0 late)
  Side last_side = Side::left;             ///< the leg whose impact it was
  bool waiting = false;                    ///< the current step is at its end, waiting for the impact
  Scalar_ waited_s = Scalar_(0);
};

template <class Scalar_> struct StabilizerInput {
  double time_s = 0.0;
  Scalar_ dt_s = Scalar_(0);  ///< since the last frame (0 in the first)
  const SensorReadings<Scalar_>* sensors = nullptr;  ///< this frame's readings (never null in update())
  ContactUpdate<Scalar_> contact{};
  WalkerState state = WalkerState::standing;
  Side swing = Side::left;
  Scalar_ step_progress = Scalar_(0);
  LegPhase<Scalar_> left{}, right{};
  StepPlan<Scalar_> plan{};
  StepTiming<Scalar_> timing{};
  Scalar_ steps_per_s = Scalar_(4);
  Vec<Scalar_, 2> tilt_rad = Vec<Scalar_, 2>::Zero();  ///< the torso's (roll, pitch) from the attitude source
};

/// Corrections of one leg: its sole's target moved by `p_sole_m` (torso frame)
/// and turned by `yaw_rad` before the IK; the hip and ankle turned by these
/// angles about the torso's +x (roll) and +y (pitch) axes after it.
template <class Scalar_> struct LegCorrection {
  Vec3<Scalar_> p_sole_m = Vec3<Scalar_>::Zero();
  Scalar_ yaw_rad = Scalar_(0);
  Scalar_ hip_roll_rad = Scalar_(0), ankle_roll_rad = Scalar_(0);
  Scalar_ hip_pitch_rad = Scalar_(0), ankle_pitch_rad = Scalar_(0);
  Scalar_ shoulder_pitch_rad = Scalar_(0), shoulder_roll_rad = Scalar_(0);
};

template <class Scalar_> struct StabilizerOutput {
  /// The torso moved over the ground, m (x, y): every sole target moves by the opposite.
  Vec<Scalar_, 2> torso_shift_m = Vec<Scalar_, 2>::Zero();
  std::array<LegCorrection<Scalar_>, 2> leg{};  ///< by Side (left, right)
  /// Do not start the next step yet (the hip strategy: wait until the lifted
  /// foot is down again, thesis §6.5.3); the walker keeps waiting up to its
  /// longest wait.
  bool hold_step = false;
};

/// A type T models Stabilizer if `t.update(in, out)` (noexcept) fills the
/// corrections of this frame into out (which the walker zeroes before the
/// call) and `t.reset()` restores its start state. Outputs must be finite;
/// the walker clamps the joints to their limits afterwards.
template <class T>
concept Stabilizer = requires(T t, const StabilizerInput<typename T::Scalar>& in,
                              StabilizerOutput<typename T::Scalar>& out) {
  typename T::Scalar;
  { t.update(in, out) } noexcept;
  { t.reset() } noexcept;
};

/// The do-nothing stabiliser.
template <class Scalar_> struct NoStabilizer {
  using Scalar = Scalar_;
  void update(const StabilizerInput<Scalar>&, StabilizerOutput<Scalar>&) noexcept {}
  void reset() noexcept {}
};

static_assert(Stabilizer<NoStabilizer<double>>);

}  // namespace legkit::gait

// The walker's use of a stabiliser's output (walker.hpp).
namespace legkit::detail {

/// Every correction of a stabiliser's output finite (the walker drops it otherwise).
template <class Scalar_> [[nodiscard]] bool all_finite(const gait::StabilizerOutput<Scalar_>& so) noexcept {
  bool ok = legkit::detail::all_finite(so.torso_shift_m);
  for (const gait::LegCorrection<Scalar_>& c : so.leg)
    ok = ok && legkit::detail::all_finite(c.p_sole_m) && legkit::detail::is_finite(c.yaw_rad) &&
         legkit::detail::is_finite(c.hip_roll_rad) && legkit::detail::is_finite(c.ankle_roll_rad) &&
         legkit::detail::is_finite(c.hip_pitch_rad) && legkit::detail::is_finite(c.ankle_pitch_rad) &&
         legkit::detail::is_finite(c.shoulder_pitch_rad) && legkit::detail::is_finite(c.shoulder_roll_rad);
  return ok;
}

/// A leg's joint turns added to the whole-body q after its IK, each through
/// its joint's role (robot adaptor, walker_robot.hpp; no such joint: none).
template <class Scalar_, int Dof>
void add_turns(Vec<Scalar_, Dof>& q, const gait::LegJointRoles<Scalar_>& roles,
               const gait::LegCorrection<Scalar_>& c) noexcept {
  const auto add = [&q](const gait::JointRole<Scalar_>& role, const Scalar_& angle) {
    if (role.index >= 0 && role.index < Dof && angle != Scalar_(0)) q(role.index) += role.sign * angle;
  };
  add(roles.hip_roll, c.hip_roll_rad);
  add(roles.ankle_roll, c.ankle_roll_rad);
  add(roles.hip_pitch, c.hip_pitch_rad);
  add(roles.ankle_pitch, c.ankle_pitch_rad);
  add(roles.shoulder_pitch, c.shoulder_pitch_rad);
  add(roles.shoulder_roll, c.shoulder_roll_rad);
}

}  // namespace legkit::detail
