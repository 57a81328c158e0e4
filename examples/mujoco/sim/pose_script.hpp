// A scripted, quasi-static FUmanoid controller for the harness: keyframes
// of the CoM's lateral target and of each foot's lift, blended with a
// half-cosine, turned into joint targets every frame by the library's IK
// (FumanoidPoser). Used for the stand/sway demo and the sway tests.
#pragma once

#include "fumanoid_poser.hpp"
#include "harness.hpp"

#include <vector>

namespace legkit::sim {

struct Keyframe {
  double time_s = 0.0;
  double com_y_m = 0.0;                 ///< CoM lateral target, world, relative to midway between the feet
  std::array<double, 2> lift_m{0.0, 0.0};  ///< left, right sole lift above the ground
};

class PoseScript {
 public:
  /// Feet stay where the stance put them at the first frame; the torso keeps
  /// its stance height and stays level.
  PoseScript(FumanoidPoser& poser, std::vector<Keyframe> keys);

  /// Swing-foot feedback (default on): while one foot is lifted, where it is
  /// is estimated from the servos' measured angles alone (library FK of both
  /// legs, stance sole flat on the ground), and an integrator shifts its
  /// target until the estimate reaches the scripted lift — the servos'
  /// compliance under load (both legs) would otherwise lower the foot.
  bool swing_feedback = true;
  double swing_gain = 0.1;  ///< integrator gain per frame (assumed; ~10 frames time constant)

  JointVector operator()(const Frame& frame);

  /// The script's state at time t (blended keyframe).
  [[nodiscard]] Keyframe at(double t) const;
  [[nodiscard]] double duration_s() const { return keys_.empty() ? 0.0 : keys_.back().time_s; }
  [[nodiscard]] int ik_failures() const { return ik_failures_; }

  /// Sway: settle, then `cycles` cycles of the CoM from over the left sole to
  /// over the right and back (amplitude: the sole's lateral offset), period_s each.
  static std::vector<Keyframe> sway(double amplitude_m, double period_s, int cycles, double settle_s = 0.5);
  /// Shift the CoM over one foot, lift the other by lift_m, hold, lower, return.
  static std::vector<Keyframe> shift_and_lift(fumanoid::Side stance_side, double amplitude_m, double lift_m,
                                              double shift_s = 2.0, double lift_s = 1.0, double hold_s = 2.0);

 private:
  FumanoidPoser& poser_;
  std::vector<Keyframe> keys_;
  bool started_ = false;
  std::array<Vec3<double>, 2> p_World_sole0_{};
  Vec3<double> p_World_torso_ = Vec3<double>::Zero();
  double torso_height_m_ = 0.0, t0_ = 0.0, com_x0_ = 0.0;
  JointVector last_{};
  int ik_failures_ = 0;
  Vec3<double> swing_offset_ = Vec3<double>::Zero();
};

}  // namespace legkit::sim
