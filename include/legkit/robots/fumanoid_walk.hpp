// The FUmanoid as a walker robot (gait/walker_robot.hpp): its 21 joints in
// one vector, the neutral stance with the CoM over the feet, and the thesis'
// geometric leg IK (§5.1) in nearest mode for every foot target.
#pragma once

#include "legkit/chain/biped.hpp"
#include "legkit/gait/adaptor_state.hpp"
#include "legkit/gait/stance.hpp"
#include "legkit/gait/walker_robot.hpp"
#include "legkit/ik/fumanoid_leg_ik.hpp"
#include "legkit/robots/fumanoid.hpp"

namespace legkit::fumanoid {

/// Whole-body joint order: left leg (LegJoint order), right leg, left arm
/// (shoulder pitch, shoulder roll, elbow), right arm, head yaw (thesis §4.1:
/// 21 DoF; the MuJoCo model's actuator order, examples/mujoco/sim).
enum BodyJoint : int {
  LEFT_LEG = 0, RIGHT_LEG = LEG_DOF, LEFT_ARM = 2 * LEG_DOF, RIGHT_ARM = LEFT_ARM + ARM_DOF, HEAD_YAW = RIGHT_ARM + ARM_DOF,
  BODY_DOF
};
static_assert(BODY_DOF == BodyChains::dof);  // the humanoid model's whole-robot order (fumanoid.hpp)

/// The adaptor. Holds the two leg solvers; cheap to copy.
template <class Scalar_> class WalkAdaptor : public gait::AdaptorState<Scalar_, BODY_DOF> {
  using State = gait::AdaptorState<Scalar_, BODY_DOF>;
  using State::index, State::sole_, State::leg_length_, State::com_height_, State::stance_, State::lower_,
      State::upper_;

 public:
  using Scalar = Scalar_;
  static constexpr int dof = BODY_DOF;
  using Joints = typename State::Joints;

  /// ik: HIP_PITCH held at ik.hip_pitch (the sole stays level), nearest mode always.
  explicit WalkAdaptor(const RobotGeometry<Scalar_>& g = {}, const LegIkOptions<Scalar_>& ik = {})
      : ik_{LegIk<Scalar_>(Side::left, g.dimensions, g.leg_limits), LegIk<Scalar_>(Side::right, g.dimensions, g.leg_limits)},
        options_(ik) {
    options_.mode = LegIkMode::nearest;
    // Limits.
    const LegIk<Scalar_>* legs[2] = {&ik_[0], &ik_[1]};
    for (int s = 0; s < 2; ++s) {
      lower_.template segment<LEG_DOF>(s * LEG_DOF) = legs[s]->lower();
      upper_.template segment<LEG_DOF>(s * LEG_DOF) = legs[s]->upper();
    }
    // Arms and head: the limits of their chains (fumanoid.hpp).
    for (const Side s : {Side::left, Side::right}) {
      const auto arm = arm_geometry(s, g.upper_body.arms);
      for (int k = 0; k < ARM_DOF; ++k) {
        lower_((s == Side::left ? LEFT_ARM : RIGHT_ARM) + k) = arm.joints[std::size_t(k)].limits.lower;
        upper_((s == Side::left ? LEFT_ARM : RIGHT_ARM) + k) = arm.joints[std::size_t(k)].limits.upper;
      }
    }
    lower_(HEAD_YAW) = g.upper_body.head.yaw.lower;
    upper_(HEAD_YAW) = g.upper_body.head.yaw.upper;
    // Neutral stance: soles level at stance_height() below the torso, under
    // the hips, moved along x until the whole-robot CoM is over their midpoint.
    const Scalar_ h = stance_height(g.dimensions);
    leg_length_ = h - g.dimensions.hip_yaw_to_roll;
    const Biped<LegChain, Scalar_> robot = make_robot<Scalar_>(g);
    BipedData<LegChain, Scalar_> data;
    Vec3<Scalar_> com = Vec3<Scalar_>::Zero();
    gait::centre_soles_under_com<Scalar_>([&](Scalar_ x) {  // the soles' midpoint under the CoM
      for (const Side s : {Side::left, Side::right}) {
        sole_[index(s)] = Vec3<Scalar_>(x, (s == Side::left ? Scalar_(1) : Scalar_(-1)) * g.dimensions.hip_offset_y, -h);
        Joints q = Joints::Zero();
        solve_leg(s, {sole_[index(s)], Scalar_(0)}, q);
        stance_.template segment<LEG_DOF>(index(s) * LEG_DOF) = q.template segment<LEG_DOF>(index(s) * LEG_DOF);
      }
      com = center_of_mass(robot, data, stance_.template segment<LEG_DOF>(LEFT_LEG),
                           stance_.template segment<LEG_DOF>(RIGHT_LEG));
      return com.x() - x;
    });
    com_height_ = com.z() + h;
  }

  gait::LegSolve solve_leg(Side s, const gait::FootTarget<Scalar_>& t, Joints& q) const noexcept {
    const auto r = ik_[index(s)].solve_torso(t.p_TorsoSole, t.yaw_rad, options_);
    q.template segment<LEG_DOF>(index(s) * LEG_DOF) = r.q;
    return {r.status, r.clamped};
  }

  /// Every FUmanoid joint turns about a +axis of the torso frame at q = 0 (fumanoid.hpp).
  [[nodiscard]] gait::LegJointRoles<Scalar_> roles(Side s) const noexcept {
    const int o = static_cast<int>(index(s)) * LEG_DOF, a = s == Side::left ? LEFT_ARM : RIGHT_ARM;
    gait::LegJointRoles<Scalar_> r;
    r.hip_roll = {o + HIP_ROLL, Scalar_(1)};
    r.hip_pitch = {o + HIP_PITCH, Scalar_(1)};
    r.ankle_pitch = {o + FOOT_PITCH, Scalar_(1)};
    r.ankle_roll = {o + FOOT_ROLL, Scalar_(1)};
    r.shoulder_pitch = {a, Scalar_(1)};
    r.shoulder_roll = {a + 1, Scalar_(1)};
    return r;
  }

  [[nodiscard]] const LegIk<Scalar_>& leg_ik(Side s) const noexcept { return ik_[index(s)]; }

 private:

  LegIk<Scalar_> ik_[2];
  LegIkOptions<Scalar_> options_;
};

}  // namespace legkit::fumanoid
