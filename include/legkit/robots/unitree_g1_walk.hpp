// The Unitree G1 as a walker robot (gait/walker_robot.hpp): its 29 joints in
// the humanoid model's order (unitree_g1.hpp), the pelvis as the walker's
// torso frame (the legs hang from it; the waist is held straight), a
// knees-bent stance with the CoM over the feet, and each leg's IK generated
// from its chain type (ik/leg_ik.hpp: the hip pitch-roll-yaw family; the G1's
// axes miss each other by centimetres, so its closed form seeds Newton steps on
// the exact chain, every answer checked there).
#pragma once

#include "legkit/chain/humanoid.hpp"
#include "legkit/core/rotation.hpp"
#include "legkit/gait/adaptor_state.hpp"
#include "legkit/gait/stance.hpp"
#include "legkit/gait/walker_params.hpp"
#include "legkit/gait/walker_policies.hpp"
#include "legkit/gait/walker_robot.hpp"
#include "legkit/ik/leg_ik.hpp"
#include "legkit/robots/unitree_g1.hpp"
#include "legkit/stabilize/gyro_feedback.hpp"

namespace legkit::unitree_g1 {

/// Stance parameters (assumed; tune on the robot).
template <class Scalar_> struct StanceParams {
  /// The pelvis this much lower than with straight legs (knees bent), m: the
  /// stance of tests/sim/test_sim_g1.cpp.
  Scalar_ knee_bend_drop_m = Scalar_(0.04);
  /// Arms as in the Menagerie model's "stand" keyframe (g1.xml): shoulder
  /// pitch, |shoulder roll|, elbow, rad.
  Scalar_ shoulder_pitch_rad = Scalar_(0.2), shoulder_roll_rad = Scalar_(0.2), elbow_rad = Scalar_(1.28);
  /// The CoM over the middle of the footprints (which reach 12 cm ahead of the
  /// ankle and 5 cm behind it: unitree_g1::footprint), not over the ankles.
  bool com_over_footprint_middle = true;
};

template <class Scalar_> class WalkAdaptor : public gait::AdaptorState<Scalar_, BodyChains::dof> {
  using State = gait::AdaptorState<Scalar_, BodyChains::dof>;
  using State::index, State::sole_, State::leg_length_, State::com_height_, State::stance_, State::lower_,
      State::upper_;

 public:
  using Scalar = Scalar_;
  using Body = Humanoid<BodyChains, Scalar_>;
  static constexpr int dof = BodyChains::dof;
  using Joints = typename State::Joints;
  using LegQ = Vec<Scalar_, LEG_DOF>;

  explicit WalkAdaptor(const StanceParams<Scalar_>& sp = {})
      : body_(humanoid_geometry<double>()), ik_{LegIk<LegChain, Scalar_>(body_.left_leg, knees_bent()),
                                                LegIk<LegChain, Scalar_>(body_.right_leg, knees_bent())} {
    // A frame's budget: the walker's targets lie well inside the workspace,
    // and a target the branches miss (unreachable, at a limit) is clamped by
    // the nearest mode; 8 spread restarts (not LegIk's 64) bound such a call
    // at ~0.4 ms here (assumed; the walker's IK has never fallen back this far).
    for (auto& ik : ik_) ik.lm_restarts = 8;
    lower_ = body_.q_lower;
    upper_ = body_.q_upper;
    for (std::size_t a = 0; a < 2; ++a) {
      const int o = BodyChains::limb_offset[a];
      stance_(o + SHOULDER_PITCH) = sp.shoulder_pitch_rad;
      stance_(o + SHOULDER_ROLL) = a == 0 ? sp.shoulder_roll_rad : -sp.shoulder_roll_rad;
      stance_(o + ELBOW) = sp.elbow_rad;
    }
    stance_ = stance_.cwiseMax(lower_).cwiseMin(upper_);
    HumanoidData<BodyChains, Scalar_> data;
    forward_kinematics(body_, data, Joints::Zero());
    const Vec3<Scalar_> straight[2] = {X_PelvisSole(data, Side::left).p, X_PelvisSole(data, Side::right).p};
    const Scalar_ ahead = sp.com_over_footprint_middle
                              ? Scalar_(0.5 * (footprint[0][0] + footprint[0][1]))
                              : Scalar_(0);
    Vec3<Scalar_> com = Vec3<Scalar_>::Zero();
    gait::centre_soles_under_com<Scalar_>([&](Scalar_ x) {
      for (const Side s : {Side::left, Side::right}) {
        const std::size_t i = index(s);
        sole_[i] = Vec3<Scalar_>(straight[i].x() + x, straight[i].y(), straight[i].z() + sp.knee_bend_drop_m);
        solve_leg(s, {sole_[i], Scalar_(0)}, stance_);
      }
      forward_kinematics(body_, data, stance_);
      com = center_of_mass(body_, data);
      const Scalar_ mid = Scalar_(0.5) * (X_PelvisSole(data, Side::left).p.x() + X_PelvisSole(data, Side::right).p.x());
      return com.x() - (mid + ahead);
    });
    leg_length_ = body_.left_leg.joints[0].p0.z() - sole_[0].z();  // hip pitch axis to sole
    com_height_ = com.z() - sole_[0].z();
  }

  [[nodiscard]] const Body& body() const noexcept { return body_; }

  /// The leg's joints for a sole pose in the pelvis frame (LegIk, nearest
  /// mode: ok only if the exact chain meets the target; otherwise the nearest
  /// safe q inside the limits and why). Warm-started from this leg's last ok
  /// answer (Newton steps from it; the closed form where they miss): the
  /// walker's targets move a few millimetres a frame.
  gait::LegSolve solve_leg(Side s, const gait::FootTarget<Scalar_>& t, Joints& q) noexcept {
    const std::size_t i = index(s);
    const auto r = ik_[i].solve(State::sole_pose(t), LegIkMode::nearest, last_[i]);
    if (r.ok()) last_[i] = r.q;
    q.template segment<LEG_DOF>(BodyChains::leg_offset(s)) = r.q;
    return {r.status, r.clamped};
  }

  [[nodiscard]] const LegIk<LegChain, Scalar_>& leg_ik(Side s) const noexcept { return ik_[index(s)]; }

  /// Signs from the chains' joint axes at q = 0 (unitree_g1.hpp; the hip roll
  /// and yaw axes are tilted about 10°, which the sign ignores): every leg and
  /// shoulder joint used here turns about +x or +y of the pelvis.
  [[nodiscard]] gait::LegJointRoles<Scalar_> roles(Side s) const noexcept {
    const int o = BodyChains::leg_offset(s), a = BodyChains::limb_offset[s == Side::left ? 0 : 1];
    gait::LegJointRoles<Scalar_> r;
    r.hip_roll = {o + HIP_ROLL, Scalar_(1)};
    r.hip_pitch = {o + HIP_PITCH, Scalar_(1)};
    r.ankle_pitch = {o + ANKLE_PITCH, Scalar_(1)};
    r.ankle_roll = {o + ANKLE_ROLL, Scalar_(1)};
    r.shoulder_pitch = {a + SHOULDER_PITCH, Scalar_(1)};
    r.shoulder_roll = {a + SHOULDER_ROLL, Scalar_(1)};
    return r;
  }

 private:
  /// The branch of a standing leg: knees bent (the IK's reference for choosing among its branches).
  static LegQ knees_bent() noexcept {
    LegQ q = LegQ::Zero();
    q(HIP_PITCH) = Scalar_(-0.3);
    q(KNEE) = Scalar_(0.6);
    q(ANKLE_PITCH) = Scalar_(-0.3);
    return q;
  }

  Body body_;
  LegIk<LegChain, Scalar_> ik_[2];
  LegQ last_[2] = {knees_bent(), knees_bent()};  ///< each leg's last ok answer (the warm seed)
};

/// The G1's walker parameters. Tuned in MuJoCo (`walk_demo --robot g1`, README
/// "Porting", step 6): the step frequency of its leg's pendulum (thesis §6.3,
/// 1.39 steps/s; before the gyro feedback, 2 and 2.5 fell within 3 s), a 3 cm
/// lift (with the gyro feedback 2 cm walked a third less far; 4 cm fell with
/// weaker feedback), no step synchronisation (the model has no foot load cells).
template <class Scalar_> [[nodiscard]] gait::WalkerParams<Scalar_> walker_params(const WalkAdaptor<Scalar_>& robot) {
  gait::WalkerParams<Scalar_> p;
  p.steps_per_s = gait::pendulum_step_frequency(robot.leg_length());
  p.lift_m = Scalar_(0.03);
  p.synchronise = false;
  return p;
}

/// The G1's gyro feedback (its stabiliser: no load cells). Tuned in MuJoCo
/// (`walk_demo --robot g1 --step 50`, seeds 1–6, README "Porting", step 6):
/// the hip roll of both legs against the roll rate, −0.5 rad per rad/s up to
/// 0.12 rad. Without it the G1 walked backwards out of the field within 10 s
/// (open loop and undamped servos: it fell after 16 steps). Bounds of 0.2 rad
/// or more, or gains of −0.7 and beyond, fell too. Through the ankle roll or
/// the ankle pitch instead it went backwards or fell; ankle roll added to it
/// walked less far. Tune on the robot.
template <class Scalar_> [[nodiscard]] stabilize::GyroFeedbackParams<Scalar_> gyro_feedback_params() noexcept {
  stabilize::GyroFeedbackParams<Scalar_> g;
  g.hip_roll_per_rad_s = Scalar_(-0.5);
  g.max_rad = Scalar_(0.12);
  return g;
}

/// The G1's walker policies: open loop (the model has no foot load cells, so
/// contact comes from the step timing) and the gyro feedback as its
/// stabiliser; the rest the thesis' defaults.
template <class Scalar_> struct WalkPolicies : gait::DefaultPolicies<Scalar_> {
  using Contact = gait::NoContactSensing<Scalar_>;
  using Stabilizer = stabilize::GyroFeedback<Scalar_>;
};

/// The policy instances for WalkPolicies: the gyro feedback with
/// gyro_feedback_params(), every other part default.
template <class Scalar_> [[nodiscard]] gait::WalkerParts<WalkPolicies<Scalar_>> walker_parts() noexcept {
  gait::WalkerParts<WalkPolicies<Scalar_>> parts;
  parts.stabilizer = stabilize::GyroFeedback<Scalar_>(gyro_feedback_params<Scalar_>());
  return parts;
}

}  // namespace legkit::unitree_g1
