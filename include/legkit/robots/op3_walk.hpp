// The ROBOTIS OP3 as a walker robot (gait/walker_robot.hpp): its 20 joints in
// the MuJoCo model's order, the neutral stance with the CoM over the feet,
// and the closed-form 6-DoF leg IK (op3.hpp) in nearest mode.
#pragma once

#include "legkit/core/rotation.hpp"
#include "legkit/gait/adaptor_state.hpp"
#include "legkit/gait/stance.hpp"
#include "legkit/gait/walker_robot.hpp"
#include "legkit/robots/op3.hpp"

namespace legkit::op3 {

/// Whole-body joint order (the model's l_/r_ names): left leg (LegJoint
/// order), right leg, left arm (sho_pitch, sho_roll, el), right arm, head (pan, tilt).
enum BodyJoint : int {
  LEFT_LEG = 0, RIGHT_LEG = LEG_DOF, LEFT_ARM = 2 * LEG_DOF, RIGHT_ARM = LEFT_ARM + ARM_DOF, HEAD = RIGHT_ARM + ARM_DOF,
  BODY_DOF = HEAD + HEAD_DOF
};
static_assert(BODY_DOF == BodyChains::dof);  // the humanoid model's whole-robot order (op3.hpp)

/// Stance parameters (assumed; tune on the robot).
template <class Scalar_> struct StanceParams {
  /// The hip this much lower than with straight legs (knees bent), m.
  Scalar_ knee_bend_drop_m = Scalar_(0.025);
  /// Arms and head: the model's ranges are ±π (its actuators' ctrlrange).
  Scalar_ upper_body_limit_rad = pi_v<Scalar_>;
};

template <class Scalar_> class WalkAdaptor : public gait::AdaptorState<Scalar_, BODY_DOF> {
  using State = gait::AdaptorState<Scalar_, BODY_DOF>;
  using State::index, State::sole_, State::leg_length_, State::com_height_, State::stance_, State::lower_,
      State::upper_;

 public:
  using Scalar = Scalar_;
  static constexpr int dof = BODY_DOF;
  using Joints = typename State::Joints;

  explicit WalkAdaptor(const LegLimits<Scalar_>& l = {}, const LegDimensions<Scalar_>& d = {},
                       const StanceParams<Scalar_>& sp = {})
      : ik_{LegIk<Scalar_>(Side::left, l, d), LegIk<Scalar_>(Side::right, l, d)} {
    for (const Side s : {Side::left, Side::right}) {
      const auto& m = ik_[index(s)].model();
      for (int k = 0; k < LEG_DOF; ++k) {
        lower_(offset(s) + k) = m.q_lower(k);
        upper_(offset(s) + k) = m.q_upper(k);
      }
    }
    for (int j = LEFT_ARM; j < BODY_DOF; ++j) {
      lower_(j) = -sp.upper_body_limit_rad;
      upper_(j) = sp.upper_body_limit_rad;
    }
    const Scalar_ h = d.hip_yaw_to_roll + d.thigh + d.shank + d.ankle_to_sole - sp.knee_bend_drop_m;
    leg_length_ = h - d.hip_yaw_to_roll;
    const Biped<LegChain, Scalar_> robot = make_robot<Scalar_>(l);
    BipedData<LegChain, Scalar_> data;
    Vec3<Scalar_> com = Vec3<Scalar_>::Zero();
    gait::centre_soles_under_com<Scalar_>([&](Scalar_ x) {  // the soles' midpoint under the CoM
      for (const Side s : {Side::left, Side::right}) {
        sole_[index(s)] = Vec3<Scalar_>(x, (s == Side::left ? Scalar_(1) : Scalar_(-1)) * d.hip_offset_y, -h);
        solve_leg(s, {sole_[index(s)], Scalar_(0)}, stance_);
      }
      com = center_of_mass(robot, data, stance_.template segment<LEG_DOF>(LEFT_LEG),
                           stance_.template segment<LEG_DOF>(RIGHT_LEG));
      return com.x() - x;
    });
    com_height_ = com.z() + h;
  }

  gait::LegSolve solve_leg(Side s, const gait::FootTarget<Scalar_>& t, Joints& q) noexcept {
    const auto r = ik_[index(s)].solve(State::sole_pose(t), LegIkMode::nearest);
    q.template segment<LEG_DOF>(offset(s)) = r.q;
    return {r.status, r.clamped};
  }

  /// Signs from the model's joint axes (op3_nomesh.xml): hip roll and shoulder
  /// roll turn about −x; the right leg's pitch axes and the left ankle pitch about −y.
  [[nodiscard]] gait::LegJointRoles<Scalar_> roles(Side s) const noexcept {
    const bool left = s == Side::left;
    const int o = offset(s), a = left ? LEFT_ARM : RIGHT_ARM;
    gait::LegJointRoles<Scalar_> r;
    r.hip_roll = {o + HIP_ROLL, Scalar_(-1)};
    r.hip_pitch = {o + HIP_PITCH, left ? Scalar_(1) : Scalar_(-1)};
    r.ankle_pitch = {o + ANK_PITCH, left ? Scalar_(-1) : Scalar_(1)};
    r.ankle_roll = {o + ANK_ROLL, Scalar_(1)};
    r.shoulder_pitch = {a, left ? Scalar_(1) : Scalar_(-1)};
    r.shoulder_roll = {a + 1, Scalar_(-1)};
    return r;
  }

 private:
  static constexpr int offset(Side s) noexcept { return s == Side::left ? LEFT_LEG : RIGHT_LEG; }

  LegIk<Scalar_> ik_[2];
};

}  // namespace legkit::op3
