// The Unitree G1 as a walker robot (gait/walker_robot.hpp): its 29 joints in
// the humanoid model's order (unitree_g1.hpp), the pelvis as the walker's
// torso frame (the legs hang from it; the waist is held straight), a
// knees-bent stance with the CoM over the feet, and each leg's IK on the
// exact chain (its hip axes are tilted and offset: no closed form of today's
// families fits), warm-started from the leg's last solution.
#pragma once

#include "legkit/chain/humanoid.hpp"
#include "legkit/chain/numeric_ik.hpp"
#include "legkit/core/rotation.hpp"
#include "legkit/gait/stance.hpp"
#include "legkit/gait/walker_robot.hpp"
#include "legkit/robots/unitree_g1.hpp"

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

template <class Scalar_> class WalkAdaptor {
 public:
  using Scalar = Scalar_;
  using Body = Humanoid<BodyChains, Scalar_>;
  static constexpr int dof = BodyChains::dof;
  using Joints = Vec<Scalar_, dof>;
  using LegQ = Vec<Scalar_, LEG_DOF>;

  explicit WalkAdaptor(const StanceParams<Scalar_>& sp = {})
      : body_(humanoid_geometry<double>()) {
    lower_ = body_.q_lower;
    upper_ = body_.q_upper;
    // Bounded work per frame: warm-started, few iterations, no restarts.
    options_.max_iterations = 20;
    options_.restarts = 0;
    options_.tolerance_position = Scalar_(sizeof(Scalar_) == 4 ? 2e-5 : 1e-8);
    options_.tolerance_rotation = Scalar_(sizeof(Scalar_) == 4 ? 2e-5 : 1e-8);
    LegQ bent = LegQ::Zero();  // knees bent: the solution branch of a standing leg
    bent(HIP_PITCH) = Scalar_(-0.3);
    bent(KNEE) = Scalar_(0.6);
    bent(ANKLE_PITCH) = Scalar_(-0.3);
    last_[0] = last_[1] = bent;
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
        options_.max_iterations = 200;  // construction: converge from the bent seed
        solve_leg(s, {sole_[i], Scalar_(0)}, stance_);
        options_.max_iterations = 20;
      }
      forward_kinematics(body_, data, stance_);
      com = center_of_mass(body_, data);
      const Scalar_ mid = Scalar_(0.5) * (X_PelvisSole(data, Side::left).p.x() + X_PelvisSole(data, Side::right).p.x());
      return com.x() - (mid + ahead);
    });
    leg_length_ = body_.left_leg.joints[0].p0.z() - sole_[0].z();  // hip pitch axis to sole
    com_height_ = com.z() - sole_[0].z();
  }

  [[nodiscard]] Vec3<Scalar_> neutral_sole(Side s) const noexcept { return sole_[index(s)]; }
  [[nodiscard]] Scalar_ leg_length() const noexcept { return leg_length_; }
  [[nodiscard]] Scalar_ com_height() const noexcept { return com_height_; }
  [[nodiscard]] const Joints& stance() const noexcept { return stance_; }
  [[nodiscard]] const Joints& lower() const noexcept { return lower_; }
  [[nodiscard]] const Joints& upper() const noexcept { return upper_; }
  [[nodiscard]] const Body& body() const noexcept { return body_; }

  /// The leg's joints for a sole pose in the pelvis frame, from the leg's last
  /// answer; if the solver does not meet the target within the tolerances
  /// (out of reach, held by a limit, or the frame's iterations spent), its best
  /// q inside the limits and `too_far` (clamped). Bounded: ≤ 20 iterations.
  gait::LegSolve solve_leg(Side s, const gait::FootTarget<Scalar_>& t, Joints& q) noexcept {
    const std::size_t i = index(s);
    PoseTask<Scalar_> task;
    task.X_target.p = t.p_TorsoSole;
    task.X_target.R = rot_z(t.yaw_rad);
    if (!task.X_target.p.allFinite() || !std::isfinite(t.yaw_rad)) {
      q.template segment<LEG_DOF>(BodyChains::leg_offset(s)) = last_[i];
      return {LegIkStatus::invalid_input, true};
    }
    const auto r = solve_ik(body_.leg(s), data_[i], last_[i], options_, task);
    const LegQ qi = body_.leg(s).clamp(r.q);
    const bool usable = qi.allFinite();
    if (usable) last_[i] = qi;
    q.template segment<LEG_DOF>(BodyChains::leg_offset(s)) = last_[i];
    if (r.ok() && usable) return {LegIkStatus::ok, false};
    return {r.status == IkStatus::invalid_input ? LegIkStatus::invalid_input : LegIkStatus::too_far, true};
  }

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
  static constexpr std::size_t index(Side s) noexcept { return s == Side::left ? 0 : 1; }

  Body body_;
  Data<LegChain, Scalar_> data_[2]{};
  IkOptions<Scalar_> options_{};
  LegQ last_[2] = {LegQ::Zero(), LegQ::Zero()};  ///< each leg's last answer: the next frame's seed
  Vec3<Scalar_> sole_[2] = {Vec3<Scalar_>::Zero(), Vec3<Scalar_>::Zero()};
  Scalar_ leg_length_ = Scalar_(0), com_height_ = Scalar_(0);
  Joints stance_ = Joints::Zero(), lower_ = Joints::Zero(), upper_ = Joints::Zero();
};

static_assert(gait::WalkerRobot<WalkAdaptor<double>>);
static_assert(gait::WalkerRobot<WalkAdaptor<float>>);

}  // namespace legkit::unitree_g1
