// The push test of thesis §8.3 with the walker: the FUmanoid walking in place
// or forward is hit by the 1.5 m, 250 g pendulum (pendulum.hpp) at a chosen
// energy, side and phase of its gait cycle; it survives when it does not fall
// (neither the harness' fall check nor the walker's fall detector) within
// 3 s after the impact while it keeps walking.
#pragma once

#include "walk_runner.hpp"

#include <optional>
#include <utility>
#include <string>
#include <vector>

namespace legkit::sim {

enum class PushGait { in_place, forward };
enum class PushFrom { left, right, front, back };
const char* to_string(PushGait g);
const char* to_string(PushFrom f);

/// Release angle for a pendulum energy: the thesis' angles for its four
/// energies (Table 8.1), else θ = acos(1 − E/(m·g·L)) (E ≤ 2·m·g·L).
double push_release_angle_rad(double energy_J, const PendulumParams& p = {});
/// Time from release to the vertical, s: sqrt(L/g)·K(sin(θ/2)).
double pendulum_swing_time_s(double angle_rad, const PendulumParams& p = {});

/// The push test's configurations (the stabilisers at their defaults):
/// the ankle strategy, ankle + hip (the thesis'), and the recommended one,
/// ankle + capture-point stepping.
StabilizerSetup ankle_stabilizer();
StabilizerSetup thesis_stabilizer();
StabilizerSetup recommended_stabilizer();
/// The recommended setup plus the sagittal ankle strategy (pushes from the front and the back).
StabilizerSetup sagittal_stabilizer();

struct PushOutcome {
  bool hit = false;        ///< the bob touched the robot
  bool survived = false;   ///< hit, and no fall within survive_s after it
  double energy_J = 0.0;   ///< measured at impact
  double impact_s = 0.0;
  double planned_s = 0.0;  ///< when the impact was planned (the phase's time in the undisturbed walk)
  double fall_s = -1.0;    ///< when it fell (−1: it did not)
  double phase = 0.0;      ///< the impact's place in the gait cycle, [0, 1)
};

/// One gait and one stabiliser configuration; construction walks once
/// without a push to learn where the torso is when, so the pendulum can be
/// hung where the impact will be.
class PushTest {
 public:
  static constexpr double forward_speed_m_s = 0.12;  ///< "a moderate step": 30 mm at 4 steps/s (thesis max 72 mm)
  static constexpr double window_start_s = 3.0;      ///< after the slow start, walking steadily
  static constexpr double survive_s = 3.0;

  PushTest(PushGait gait, std::optional<StabilizerSetup> stabilizer);
  /// A push at phase ∈ [0, 1) of the gait cycle after window_start_s.
  /// csv_path: the harness' per-frame CSV of this run (empty: none).
  /// render: record the run (recorder.hpp; the result in detail->render).
  [[nodiscard]] PushOutcome push(double energy_J, PushFrom from, double phase, WalkResult* detail = nullptr,
                                 const std::string& csv_path = {}, const RenderOptions* render = nullptr) const;
  /// The undisturbed walk survived as long as a push run lasts.
  [[nodiscard]] bool baseline_walks() const { return baseline_ok_; }
  /// The walker's swing leg (0 left, 1 right) and its step progress at time t
  /// of the undisturbed walk: where a push at t finds the gait (a pushed run is
  /// the same walk until its impact).
  [[nodiscard]] std::pair<int, double> gait_at(double t) const;

 private:
  [[nodiscard]] WalkSetup setup(double duration_s) const;
  PushGait gait_;
  std::optional<StabilizerSetup> stabilizer_;
  std::vector<WalkLogRow> log_;
  bool baseline_ok_ = false;
};

}  // namespace legkit::sim
