// The ROBOTIS OP3, legkit's second reference robot: a kid-size humanoid with
// the standard 6-DoF leg; its IK: six_dof_leg_ik.hpp in closed form, checked
// on the exact chain by newton_refine.hpp if asked (LegIk::check_on_chain).
//
// Numbers from the MuJoCo Menagerie model robotis_op3/op3.xml (commit
// 361161b2b9b901d8f4133cb113aa6b26c8ca1bdc, google-deepmind/mujoco_menagerie,
// derived there from ROBOTIS' public URDF), Apache License 2.0; the same model
// without meshes ships in examples/mujoco/models/. Frames as in the model (REP-103);
// joint angles equal the model's joint positions, signs included. Arms and
// head are chains too (make_humanoid()); legkit_import regenerates these
// numbers from the model (tests/sim/test_sim_import.cpp).
#pragma once

#include "legkit/chain/biped.hpp"
#include "legkit/chain/humanoid.hpp"
#include "legkit/ik/newton_refine.hpp"
#include "legkit/ik/six_dof_leg_ik.hpp"

namespace legkit::op3 {

using legkit::Side;  // one Side for every robot

/// Index of each leg joint in a leg's q (the model's l_/r_ joint names).
enum LegJoint : int { HIP_YAW = 0, HIP_ROLL, HIP_PITCH, KNEE, ANK_PITCH, ANK_ROLL, LEG_DOF };

/// Axes as the left leg has them in the model: hip yaw about −z, hip roll
/// about −x, hip pitch and knee about +y, ankle pitch about −y, ankle roll
/// about +x; then the sole. The right leg's pitch axes are reversed (−y, −y,
/// +y): its hip pitch frame is turned by π about z (so its +y is the model's
/// −y) and its ankle roll frame turned back, so both legs share this type
/// (Biped needs one) while every angle still equals the model's. Hence
/// data.X_BaseBody[HIP_PITCH..ANK_PITCH] of the right leg are the model's
/// body frames turned by π about z; all other frames are the model's.
using LegChain = Chain<Revolute<Axis::Z, -1>, Revolute<Axis::X, -1>, Revolute<Axis::Y, +1>,
                       Revolute<Axis::Y, +1>, Revolute<Axis::Y, -1>, Revolute<Axis::X, +1>, Fixed>;
static_assert(LegChain::dof == LEG_DOF);

/// Lengths of the model, m: thigh 0.11015, shank 0.11; the ankle axes cross
/// 0.0241 m ahead of the ankle-roll body origin; the sole point is 0.0305 m
/// below that crossing, on the bottom face of the foot box (the box centre is
/// 0.1 mm behind and 13 mm outward of it).
template <class Scalar_> struct LegDimensions {
  Scalar_ hip_offset_y = Scalar_(0.035), hip_yaw_to_roll = Scalar_(0.0285);
  Scalar_ roll_to_pitch_x = Scalar_(0.0241), roll_frame_x = Scalar_(-0.024);  ///< 0.1 mm apart: the hip axes miss
  Scalar_ pitch_axis_y = Scalar_(0.019);  ///< along the pitch axes, undone at the ankle roll frame
  Scalar_ thigh = Scalar_(0.11015), shank = Scalar_(0.11);
  Scalar_ ankle_roll_to_axes_x = Scalar_(0.0241), ankle_to_sole = Scalar_(0.0305);
};

/// Joint limits, rad, in q units (the model's signs). The model has none (its
/// actuators accept ±π); these are assumed from the leg's mechanics, knees
/// bending one way only, and must be tuned on the robot.
template <class Scalar_> struct LegLimits {
  Limits<Scalar_> hip_yaw{Scalar_(-1.0), Scalar_(1.0)};
  Limits<Scalar_> hip_roll{Scalar_(-0.6), Scalar_(0.6)};
  Limits<Scalar_> hip_pitch{Scalar_(-1.6), Scalar_(0.6)};  ///< left; thigh forward is q < 0
  Limits<Scalar_> knee{Scalar_(0.0), Scalar_(2.3)};        ///< left; bending is q > 0
  Limits<Scalar_> ank_pitch{Scalar_(-1.0), Scalar_(1.0)};
  Limits<Scalar_> ank_roll{Scalar_(-0.6), Scalar_(0.6)};

  /// The limits of one side: the right leg's pitch axes are reversed.
  constexpr std::array<Limits<Scalar_>, 6> of(Side side) const {
    const auto flip = [&](Limits<Scalar_> l) { return side == Side::right ? l.negated() : l; };
    return {hip_yaw, hip_roll, flip(hip_pitch), flip(knee), flip(ank_pitch), ank_roll};
  }
};

namespace detail {
template <class S> constexpr Inertial<S> body(double m, double x, double y, double z) {
  return Inertial<S>{S(m), {S(x), S(y), S(z)}};
}
/// A point given in a model frame, expressed in that frame turned by π about z.
template <class S> constexpr Inertial<S> turned(Inertial<S> b) {
  b.com[0] = -b.com[0];
  b.com[1] = -b.com[1];
  return b;
}
}  // namespace detail

/// The exact leg chain of one side in the torso (body_link) frame: placements
/// of the model, body masses and inertial CoMs (positions only; the model's
/// rotational inertia is not used by legkit).
template <class Scalar_>
constexpr ChainGeometry<LegChain, Scalar_> leg_geometry(Side side, const LegLimits<Scalar_>& l = {},
                                                        const LegDimensions<Scalar_>& d = {}) {
  using detail::body;
  using S = Scalar_;
  const bool right = side == Side::right;
  const S s = right ? S(-1) : S(1), o{}, pi = pi_v<S>;
  ChainGeometry<LegChain, S> g{};
  const auto lim = l.of(side);
  for (std::size_t k = 0; k < 6; ++k) g.joints[k].limits = lim[k];
  g.joints[0].origin = {o, s * d.hip_offset_y, o, o, o, o};
  g.joints[0].body = body<S>(0.01181, -0.00157, 0, -0.00774);
  g.joints[1].origin = {d.roll_frame_x, o, -d.hip_yaw_to_roll, o, o, o};
  g.joints[1].body = body<S>(0.17886, 0.00388, s * 0.00028, -0.01214);
  g.joints[2].origin = {d.roll_to_pitch_x, s * d.pitch_axis_y, o, o, o, right ? pi : o};
  g.joints[3].origin = {o, o, -d.thigh, o, o, o};
  g.joints[4].origin = {o, o, -d.shank, o, o, o};
  const auto hip_pitch = body<S>(0.11543, 0.00059, -s * 0.01901, -0.08408);
  const auto knee = body<S>(0.04015, 0, -s * 0.02151, -0.055);
  const auto ank_pitch = body<S>(0.17886, -0.02022, -s * 0.01872, 0.01214);
  g.joints[2].body = right ? detail::turned(hip_pitch) : hip_pitch;
  g.joints[3].body = right ? detail::turned(knee) : knee;
  g.joints[4].body = right ? detail::turned(ank_pitch) : ank_pitch;
  // Ankle roll frame, model: (−0.0241, ∓0.019, 0) in the ankle pitch frame.
  g.joints[5].origin = {s * -d.ankle_roll_to_axes_x, -d.pitch_axis_y, o, o, o, right ? pi : o};
  g.joints[5].body = body<S>(0.06934, 0.02373, s * 0.01037, -0.0276);
  g.joints[6].origin = {d.ankle_roll_to_axes_x, o, -d.ankle_to_sole, o, o, o};
  return g;
}

/// Index of each arm joint in an arm's q (the model's joint names).
enum ArmJoint : int { SHO_PITCH = 0, SHO_ROLL, EL, ARM_DOF };
/// Index of each head joint in the head's q.
enum HeadJoint : int { HEAD_PAN = 0, HEAD_TILT, HEAD_DOF };

/// The arms as in the model: shoulder pitch about +y (left) / −y (right),
/// shoulder roll about −x, elbow about +x. Zero pose: arms hanging.
using LeftArmChain = Chain<Revolute<Axis::Y, +1>, Revolute<Axis::X, -1>, Revolute<Axis::X, +1>>;
using RightArmChain = Chain<Revolute<Axis::Y, -1>, Revolute<Axis::X, -1>, Revolute<Axis::X, +1>>;
/// Head pan about +z, tilt about −y.
using HeadChain = Chain<Revolute<Axis::Z, +1>, Revolute<Axis::Y, -1>>;

/// The torso (body_link) in its own frame, the pelvis of the humanoid model.
template <class Scalar_> constexpr Inertial<Scalar_> torso() { return detail::body<Scalar_>(1.34928, -0.01501, 0.00013, 0.06582); }

/// One arm in the torso frame: the model's body positions and inertial CoMs.
/// Limits: the model has none (its actuators accept ±π), so Limits' default ±π.
template <class Scalar_, Side side> constexpr auto arm_geometry() {
  using detail::body;
  using S = Scalar_;
  const S s = side == Side::left ? S(1) : S(-1), o{};
  ChainGeometry<std::conditional_t<side == Side::left, LeftArmChain, RightArmChain>, S> g{};
  g.joints[SHO_PITCH].origin = {S(-0.001), s * S(0.06), S(0.111), o, o, o};
  g.joints[SHO_PITCH].body = body<S>(0.01176, 0, s * 0.00823, -0.00233);
  g.joints[SHO_ROLL].origin = {S(0.019), s * S(0.0285), S(-0.01), o, o, o};
  g.joints[SHO_ROLL].body = body<S>(0.17758, -0.01844, s * 0.04514, 0.00028);
  g.joints[EL].origin = {o, s * S(0.0904), S(-0.0001), o, o, o};
  g.joints[EL].body = body<S>(0.04127, -0.019, s * 0.07033, 0.0038);
  return g;
}

/// The head in the torso frame (head_pan_link, head_tilt_link of the model; no limits there either).
template <class Scalar_> constexpr ChainGeometry<HeadChain, Scalar_> head_geometry() {
  using detail::body;
  using S = Scalar_;
  const S o{};
  ChainGeometry<HeadChain, S> g{};
  g.joints[HEAD_PAN].origin = {S(-0.001), o, S(0.1365), o, o, o};
  g.joints[HEAD_PAN].body = body<S>(0.01176, 0.00233, 0, 0.00823);
  g.joints[HEAD_TILT].origin = {S(0.01), S(0.019), S(0.0285), o, o, o};
  g.joints[HEAD_TILT].body = body<S>(0.13631, 0.0023, -0.01863, 0.0277);
  return g;
}

/// The whole OP3 with articulated arms and head (no waist: the pelvis frame is
/// the torso frame, body_link). Whole-robot q: left leg, right leg, left arm,
/// right arm, head pan, head tilt (the simulation's order, op3_joint_names()).
using BodyChains = HumanoidChains<LegChain, NoWaist, LeftArmChain, RightArmChain, HeadChain>;

template <class Scalar_> constexpr HumanoidGeometry<BodyChains, Scalar_> humanoid_geometry(const LegLimits<Scalar_>& l = {}) {
  HumanoidGeometry<BodyChains, Scalar_> h{};
  h.pelvis = torso<Scalar_>();
  h.left_leg = leg_geometry<Scalar_>(Side::left, l);
  h.right_leg = leg_geometry<Scalar_>(Side::right, l);
  std::get<0>(h.limbs) = arm_geometry<Scalar_, Side::left>();
  std::get<1>(h.limbs) = arm_geometry<Scalar_, Side::right>();
  std::get<2>(h.limbs) = head_geometry<Scalar_>();
  return h;
}

template <class Scalar_> Humanoid<BodyChains, Scalar_> make_humanoid(const LegLimits<Scalar_>& l = {}) {
  return Humanoid<BodyChains, Scalar_>(humanoid_geometry<Scalar_>(l));
}

/// Torso, head and arms at their zero pose combined into one body in the
/// torso frame: the rigid upper body of Biped.
template <class Scalar_> Inertial<Scalar_> upper_body() {
  const auto g = humanoid_geometry<double>();
  const std::array<Inertial<double>, 4> parts{
      g.pelvis, as_rigid_body(std::get<0>(g.limbs)), as_rigid_body(std::get<1>(g.limbs)), as_rigid_body(std::get<2>(g.limbs))};
  const Inertial<double> u = combine(parts);
  return Inertial<Scalar_>{Scalar_(u.mass), {Scalar_(u.com[0]), Scalar_(u.com[1]), Scalar_(u.com[2])}};
}

/// The whole robot (3.15 kg as modelled) for Biped's CoM algorithms.
template <class Scalar_> Biped<LegChain, Scalar_> make_robot(const LegLimits<Scalar_>& l = {}) {
  return Biped<LegChain, Scalar_>(leg_geometry<Scalar_>(Side::left, l), leg_geometry<Scalar_>(Side::right, l),
                                  upper_body<Scalar_>());
}

/// The leg for the closed-form solver, exact: the 0.1 mm hip pitch offset lies
/// along the roll axis, and the ±0.019 m shifts along the pitch axes cancel.
template <class Scalar_>
constexpr SixDofLegGeometry<Scalar_> six_dof_geometry(Side side, const LegLimits<Scalar_>& l = {},
                                                      const LegDimensions<Scalar_>& d = {}) {
  using S = Scalar_;
  const bool right = side == Side::right;
  SixDofLegGeometry<S> g{};
  g.hip = {S(0), (right ? S(-1) : S(1)) * d.hip_offset_y, -d.hip_yaw_to_roll};
  g.thigh = d.thigh;
  g.shank = d.shank;
  g.ankle_to_sole = {S(0), S(0), -d.ankle_to_sole};
  g.hip_pitch_offset = d.roll_frame_x + d.roll_to_pitch_x;
  g.axis_sign = right ? std::array<int, 6>{-1, -1, -1, -1, 1, 1} : std::array<int, 6>{-1, -1, 1, 1, -1, 1};
  g.knee_bend = 1;
  g.limits = l.of(side);
  return g;
}

/// OP3 leg IK: the closed-form 6-DoF solution (hip offset included, exact on
/// the OP3's chain); with check_on_chain also checked and, if needed, corrected
/// by Newton steps on the exact chain to 1e-12 m/rad (double). Holds its FK
/// workspace, so use one instance per thread.
template <class Scalar_> class LegIk {
 public:
  using Result = LegIkResult<Scalar_, LEG_DOF>;

  explicit LegIk(Side side, const LegLimits<Scalar_>& l = {}, const LegDimensions<Scalar_>& d = {})
      : model_(leg_geometry<Scalar_>(side, l, d)), closed_(six_dof_geometry<Scalar_>(side, l, d)) {}

  /// X_TorsoSole: the target sole pose in the torso frame.
  Result solve(const Pose<Scalar_>& X_TorsoSole, LegIkMode mode = LegIkMode::exact) noexcept {
    using S = Scalar_;
    Result seed = closed_.solve(X_TorsoSole, LegIkMode::nearest);  // finite, in limits
    if (seed.status == LegIkStatus::invalid_input || seed.status == LegIkStatus::not_a_rotation) {
      seed.clamped = mode == LegIkMode::nearest;
      return seed;
    }
    Result r = seed;
    r.clamped = false;
    if (seed.ok() && !check_on_chain) return r;
    if (seed.ok()) {
      NewtonOptions<S> newton;  // tolerances: the FK's rounding level (float: ~1 ulp of FK)
      newton.max_steps = max_newton_steps;
      const RefineResult<S> fit = newton_refine(model_, data_, X_TorsoSole, r.q, newton);
      r.status = fit.converged ? LegIkStatus::ok : LegIkStatus::too_far;  // only at the reach boundary
      for (int k = 0; k < LEG_DOF && r.ok(); ++k)
        if (!legkit::detail::snap_into(r.q(k), model_.q_lower(k), model_.q_upper(k), legkit::detail::limit_slack<S>())) {
          r.status = LegIkStatus::joint_limit;
          r.joint = k;
        }
      if (r.ok()) return r;
    }
    r.q = mode == LegIkMode::nearest ? seed.q : model_.clamp(Vec<S, LEG_DOF>::Zero());
    r.clamped = mode == LegIkMode::nearest;
    return r;
  }

  const Model<LegChain, Scalar_>& model() const noexcept { return model_; }
  const SixDofLegIk<Scalar_>& closed_form() const noexcept { return closed_; }

  /// Check the closed form on the exact chain (one FK) and correct it with
  /// Newton steps if needed. The closed form models every OP3 offset, so this
  /// only guards against rounding and hand-edited chains; off (the default)
  /// saves one FK, about 130 ns.
  bool check_on_chain = false;
  int max_newton_steps = 4;  ///< assumed margin; none are taken on the OP3's own chain

 private:
  Model<LegChain, Scalar_> model_;
  SixDofLegIk<Scalar_> closed_;
  Data<LegChain, Scalar_> data_{};
};

}  // namespace legkit::op3
