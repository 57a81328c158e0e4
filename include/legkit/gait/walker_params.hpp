// The walker's parameters, its per-frame report and its frame output
// (thesis §6.1–6.2). Every default says where it comes from.
#pragma once

#include "legkit/core/policy_status.hpp"
#include "legkit/gait/events.hpp"
#include "legkit/gait/footstep.hpp"
#include "legkit/gait/kick.hpp"
#include "legkit/gait/odometry.hpp"
#include "legkit/gait/stabilizer.hpp"
#include "legkit/gait/walker_robot.hpp"

#include <array>
#include <cmath>
#include <cstdint>

namespace legkit::gait {

template <class Scalar_> struct WalkerParams {
  /// Steps per second: 4, the thesis' results (§8); pendulum_step_frequency()
  /// gives the passive-dynamic value for a leg length. valid() takes 0.1-20:
  /// below a step per 10 s no gait is meant, and a tiny value (a float
  /// subnormal, found by fuzz_walker) made the step period overflow to inf.
  Scalar_ steps_per_s = Scalar_(4);
  /// Step height h, m (assumed: 2 cm for a 60 cm robot; tune on the robot).
  Scalar_ lift_m = Scalar_(0.02);
  /// Slow start (thesis §7): steps in place while the step height and the
  /// sway ramp up from 0; the command is taken only after them (assumed: 4).
  std::uint32_t slow_start_steps = 4;
  /// Step synchronisation (thesis §6.2): a touchdown of the swing foot in the
  /// last `sync_window` of its step (fraction of a step) ends the step at the
  /// impact; an earlier one is early (the step runs to its end). Assumed ¼.
  Scalar_ sync_window = Scalar_(0.25);
  /// Longest wait at the end of a step for a late impact, fraction of a step
  /// (assumed ½; then the next step starts anyway, timing "missed").
  Scalar_ max_wait = Scalar_(0.5);
  /// Synchronise to the contact sensing at all (ignored without sensors).
  bool synchronise = true;
  /// After this many missed impacts of one foot in a row its contact is
  /// taken as failed (a dead load cell): the walker stops waiting for that
  /// foot until it sees it touch down again, and reports it (assumed: 3).
  std::uint32_t missed_impacts_to_degrade = 3;
  /// The soles' neutral places moved outward by this, m, each (assumed 0).
  Scalar_ stance_widening_m = Scalar_(0);
  /// The torso's neutral place ahead of the feet' midpoint, m (assumed 0).
  Scalar_ torso_offset_x_m = Scalar_(0);
  /// A frame-time step beyond this is taken as this, and reported, s
  /// (assumed: 8 frames at the thesis' minimum of 80 frames/s).
  Scalar_ max_frame_dt_s = Scalar_(0.1);
  /// Footsteps, positioning steps and kicks (thesis §7): their reach and
  /// geometry. Checked when a motion is requested, not by valid() (walking
  /// on commands does not use them).
  FootstepParams<Scalar_> footsteps{};
  KickParams<Scalar_> kick{};

  [[nodiscard]] bool valid() const noexcept {
    using std::isfinite;
    return isfinite(steps_per_s) && steps_per_s >= Scalar_(0.1) && steps_per_s <= Scalar_(20) && isfinite(lift_m) &&
           lift_m >= Scalar_(0) && lift_m < Scalar_(1) && isfinite(sync_window) && sync_window >= Scalar_(0) &&
           sync_window <= Scalar_(1) && isfinite(max_wait) && max_wait >= Scalar_(0) && max_wait <= Scalar_(10) &&
           isfinite(stance_widening_m) && std::abs(stance_widening_m) < Scalar_(1) && isfinite(torso_offset_x_m) &&
           std::abs(torso_offset_x_m) < Scalar_(1) && isfinite(max_frame_dt_s) && max_frame_dt_s > Scalar_(0) &&
           max_frame_dt_s <= Scalar_(1);
  }
};

/// What happened to the frame time.
enum class FrameTime : std::uint8_t {
  ok,
  first,           ///< the first frame: nothing advanced
  nonfinite,       ///< NaN/inf: nothing advanced, targets recomputed at the held phase
  not_increasing,  ///< zero, negative or backwards: nothing advanced
  too_large,       ///< beyond max_frame_dt_s: advanced by max_frame_dt_s
};

constexpr const char* to_string(FrameTime t) noexcept {
  switch (t) {
    case FrameTime::ok: return "ok";
    case FrameTime::first: return "first frame";
    case FrameTime::nonfinite: return "non-finite time";
    case FrameTime::not_increasing: return "time not increasing";
    case FrameTime::too_large: return "time step too large";
  }
  return "?";
}

/// Everything the frame had to correct or hold; all ok is the normal case.
struct WalkerReport {
  bool config_valid = true;                          ///< WalkerParams::valid(); if not, the stance is held
  FrameTime time = FrameTime::ok;
  PolicyStatus command = PolicyStatus::ok;           ///< the input filter's last status (set_command)
  PolicyStatus limiter = PolicyStatus::ok;           ///< at the last step boundary
  bool command_clipped = false;                      ///< the speed limiter scaled the last plan's command
  PolicyStatus contact = PolicyStatus::ok;
  PolicyStatus fall = PolicyStatus::ok;
  std::array<LegSolve, 2> ik{};                      ///< by Side
  bool stabilizer_nonfinite = false;                 ///< a non-finite correction was dropped
  std::array<bool, 2> contact_degraded{};            ///< by Side: its impacts missed repeatedly, not waited for
  std::uint8_t joints_clamped = 0;                   ///< joints put back inside their limits after the stabiliser
  [[nodiscard]] bool ok() const noexcept {
    return config_valid && (time == FrameTime::ok || time == FrameTime::first) && command == PolicyStatus::ok &&
           limiter == PolicyStatus::ok && !command_clipped && contact == PolicyStatus::ok &&
           fall == PolicyStatus::ok && ik[0].status == LegIkStatus::ok && ik[1].status == LegIkStatus::ok &&
           !stabilizer_nonfinite && joints_clamped == 0 && !contact_degraded[0] && !contact_degraded[1];
  }
};

/// One frame's output: all joint targets (the robot's joint order), inside
/// their limits and finite whatever the input, and what produced them.
template <class Scalar_, int Dof> struct WalkerFrame {
  static constexpr std::size_t max_events = 8;
  Vec<Scalar_, Dof> q = Vec<Scalar_, Dof>::Zero();
  WalkerState state = WalkerState::standing;
  WalkerReport report{};
  Side swing = Side::left;
  Scalar_ step_progress = Scalar_(0);
  std::uint32_t step = 0;          ///< steps completed since the walker was made
  StepPlan<Scalar_> plan{};        ///< of the running step
  StepTiming<Scalar_> timing{};
  std::array<FootTarget<Scalar_>, 2> feet{};  ///< the IK's targets, by Side
  Vec<Scalar_, 2> torso_shift_m = Vec<Scalar_, 2>::Zero();  ///< weight shift + stabiliser
  Odometry<Scalar_> odometry{};    ///< the torso's pose from the completed steps (no slip assumed)
  Vec<Scalar_, 2> tilt_rad = Vec<Scalar_, 2>::Zero();  ///< torso (roll, pitch) from the attitude source
  std::array<WalkerEvent<Scalar_>, max_events> events{};
  std::size_t n_events = 0;
  StepSource source = StepSource::command;  ///< where the running step's plan came from
  std::size_t footsteps_queued = 0;         ///< steps waiting in the footstep queue
};

}  // namespace legkit::gait
