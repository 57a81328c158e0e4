#include "pose_script.hpp"

#include <cmath>
#include <numbers>

namespace legkit::sim {

PoseScript::PoseScript(FumanoidPoser& poser, std::vector<Keyframe> keys) : poser_(poser), keys_(std::move(keys)) {}

Keyframe PoseScript::at(double t) const {
  if (keys_.empty()) return {};
  if (t <= keys_.front().time_s) return keys_.front();
  for (std::size_t i = 1; i < keys_.size(); ++i) {
    const Keyframe& a = keys_[i - 1];
    const Keyframe& b = keys_[i];
    if (t <= b.time_s) {
      const double u = b.time_s > a.time_s ? (t - a.time_s) / (b.time_s - a.time_s) : 1.0;
      const double w = 0.5 - 0.5 * std::cos(std::numbers::pi * u);  // zero velocity at each keyframe
      Keyframe k;
      k.time_s = t;
      k.com_y_m = a.com_y_m + w * (b.com_y_m - a.com_y_m);
      for (std::size_t f = 0; f < 2; ++f) k.lift_m[f] = a.lift_m[f] + w * (b.lift_m[f] - a.lift_m[f]);
      return k;
    }
  }
  return keys_.back();
}

JointVector PoseScript::operator()(const Frame& frame) {
  if (!started_) {
    // The stance the robot stands in: feet straight under the hips, torso at
    // the stance height; positions relative to where the torso is now.
    started_ = true;
    t0_ = frame.time_s;
    p_World_torso_ = frame.truth.p_World_torso;
    p_World_torso_.z() = 0.0;
    torso_height_m_ = fumanoid::stance_height(poser_.geometry().dimensions);
    for (std::size_t f = 0; f < 2; ++f) {
      const auto side = f == 0 ? fumanoid::Side::left : fumanoid::Side::right;
      p_World_sole0_[f] = p_World_torso_ + poser_.p_Torso_sole_nominal(side) + Vec3<double>(0, 0, torso_height_m_);
    }
    last_ = FumanoidPoser::whole_body(poser_.q_left, poser_.q_right);
    com_x0_ = p_World_torso_.x() + poser_.com_torso(poser_.q_left, poser_.q_right).x();
  }
  const Keyframe k = at(frame.time_s - t0_);
  std::array<Vec3<double>, 2> soles = p_World_sole0_;
  for (std::size_t f = 0; f < 2; ++f) soles[f].z() += k.lift_m[f];
  // Sagittally the CoM stays where the stance has it; only y is scripted.
  const Eigen::Vector2d target(com_x0_, 0.5 * (p_World_sole0_[0].y() + p_World_sole0_[1].y()) + k.com_y_m);
  JointVector q;
  Vec3<double> p = p_World_torso_;
  if (poser_.pose_over(soles, target, torso_height_m_, q, p)) {
    p_World_torso_ = p;
    last_ = q;
  } else {
    ++ik_failures_;
    return last_;
  }
  const bool one_lifted = (k.lift_m[0] > 0.0) != (k.lift_m[1] > 0.0);
  if (!swing_feedback || !one_lifted || frame.q_measured.size() < 14) {
    swing_offset_.setZero();
    return last_;
  }
  const std::size_t swing = k.lift_m[0] > 0.0 ? 0 : 1, stance = 1 - swing;
  const auto side = [](std::size_t f) { return f == 0 ? fumanoid::Side::left : fumanoid::Side::right; };
  const auto measured = [&](std::size_t f) -> FumanoidPoser::LegQ {
    return frame.q_measured.segment<7>(7 * static_cast<int>(f));
  };
  // Stance sole flat at its planned place: X_World_torso = X_World_sole · X_Torso_sole⁻¹.
  Pose<double> X_World_stance;
  X_World_stance.p = soles[stance];
  const Pose<double> X_World_torso = X_World_stance * poser_.X_Torso_sole(side(stance), measured(stance)).inverse();
  const Vec3<double> p_est = X_World_torso * poser_.X_Torso_sole(side(swing), measured(swing)).p;
  swing_offset_ += swing_gain * (soles[swing] - p_est);
  swing_offset_ = swing_offset_.cwiseMax(Vec3<double>::Constant(-0.03)).cwiseMin(Vec3<double>::Constant(0.03));
  FumanoidPoser::LegQ q_swing = swing == 0 ? poser_.q_left : poser_.q_right;
  if (poser_.leg(side(swing), soles[swing] + swing_offset_ - p_World_torso_, q_swing)) {
    last_.segment<7>(7 * static_cast<int>(swing)) = q_swing;
  } else {
    ++ik_failures_;
  }
  return last_;
}

std::vector<Keyframe> PoseScript::sway(double a, double period_s, int cycles, double settle_s) {
  std::vector<Keyframe> k;
  k.push_back({0.0, 0.0, {0.0, 0.0}});
  k.push_back({settle_s, 0.0, {0.0, 0.0}});
  double t = settle_s;
  for (int c = 0; c < cycles; ++c) {
    k.push_back({t += 0.25 * period_s, a, {0.0, 0.0}});
    k.push_back({t += 0.5 * period_s, -a, {0.0, 0.0}});
    k.push_back({t += 0.25 * period_s, 0.0, {0.0, 0.0}});
  }
  k.push_back({t + settle_s, 0.0, {0.0, 0.0}});
  return k;
}

std::vector<Keyframe> PoseScript::shift_and_lift(fumanoid::Side stance_side, double a, double lift_m, double shift_s,
                                                 double lift_s, double hold_s) {
  const bool left = stance_side == fumanoid::Side::left;
  const double y = left ? a : -a;
  const std::array<double, 2> up = left ? std::array<double, 2>{0.0, lift_m} : std::array<double, 2>{lift_m, 0.0};
  std::vector<Keyframe> k;
  double t = 0.5;
  k.push_back({0.0, 0.0, {0.0, 0.0}});
  k.push_back({t, 0.0, {0.0, 0.0}});
  k.push_back({t += shift_s, y, {0.0, 0.0}});
  k.push_back({t += 0.5, y, {0.0, 0.0}});
  k.push_back({t += lift_s, y, up});
  k.push_back({t += hold_s, y, up});
  k.push_back({t += lift_s, y, {0.0, 0.0}});
  k.push_back({t += 0.5, y, {0.0, 0.0}});
  k.push_back({t += shift_s, 0.0, {0.0, 0.0}});
  k.push_back({t + 0.5, 0.0, {0.0, 0.0}});
  return k;
}

}  // namespace legkit::sim
