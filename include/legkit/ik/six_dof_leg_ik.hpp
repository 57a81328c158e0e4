// Closed-form IK of the standard 6-DoF humanoid leg: hip yaw, roll, pitch with
// intersecting axes, knee pitch, ankle pitch and roll with intersecting axes
// (Kajita et al., "Introduction to Humanoid Robotics", 2014, §2.5.1): the full
// sole pose -> six angles, failure as a value, a nearest-solution mode.
#pragma once

#include "legkit/chain/geometry.hpp"
#include "legkit/core/pose.hpp"
#include "legkit/core/rotation.hpp"
#include "legkit/ik/leg_ik_result.hpp"

#include <array>

namespace legkit {

/// Index of each joint in the 6-DoF leg's q.
enum SixDofLegJoint : int { LEG_HIP_YAW = 0, LEG_HIP_ROLL, LEG_HIP_PITCH, LEG_KNEE, LEG_ANKLE_PITCH, LEG_ANKLE_ROLL };

/// The numbers of a 6-DoF leg (m, rad). Zero pose: the leg straight down, every
/// joint frame parallel to the torso frame (REP-103). The model, from the torso:
///   X_TorsoSole = T(hip)·Rz(s0 q0)·T(hip_pitch_offset,0,0)·Rx(s1 q1)·Ry(s2 q2)·T(0,0,−thigh)
///                 ·Ry(s3 q3)·T(0,0,−shank)·Ry(s4 q4)·Rx(s5 q5)·T(ankle_to_sole)
/// with s = axis_sign: a joint turning about −x has s = −1.
template <class Scalar_> struct SixDofLegGeometry {
  std::array<Scalar_, 3> hip{};              ///< the hip axes' common point, torso frame
  Scalar_ thigh{};                           ///< hip point to the knee axis
  Scalar_ shank{};                           ///< knee axis to the ankle point (ankle axes' crossing)
  std::array<Scalar_, 3> ankle_to_sole{};    ///< the sole point from the ankle point, foot frame
  std::array<int, 6> axis_sign{1, 1, 1, 1, 1, 1};
  /// The hip pitch axis' offset along the hip roll axis from the yaw/roll
  /// crossing (0 when all three hip axes meet; OP3: 0.1 mm). It turns with the
  /// yaw only, so the solver removes it exactly by iterating the yaw.
  Scalar_ hip_pitch_offset{};
  int knee_bend = 1;  ///< default branch: sign of the knee's turn about +y (+1: the shank swings back)
  std::array<Limits<Scalar_>, 6> limits{};   ///< per joint, in q (signed) units
};

/// The pose of the sole for configuration q (the model above).
template <class Scalar_>
Pose<Scalar_> six_dof_leg_fk(const SixDofLegGeometry<Scalar_>& g, const Vec<Scalar_, 6>& q) noexcept {
  using S = Scalar_;
  const auto th = [&](int i) { return S(g.axis_sign[static_cast<std::size_t>(i)]) * q(i); };
  const Mat3<S> R_yaw = rot_z(th(0));
  const Mat3<S> R_hip = R_yaw * rot_x(th(1)) * rot_y(th(2));
  const Mat3<S> R_shank = R_hip * rot_y(th(3));
  const Mat3<S> R_foot = R_shank * rot_y(th(4)) * rot_x(th(5));
  Pose<S> X;
  X.R = R_foot;
  X.p = Vec3<S>(g.hip[0], g.hip[1], g.hip[2]) + g.hip_pitch_offset * R_yaw.col(0) - g.thigh * R_hip.col(2) -
        g.shank * R_shank.col(2) +
        R_foot * Vec3<S>(g.ankle_to_sole[0], g.ankle_to_sole[1], g.ankle_to_sole[2]);
  return X;
}

/// The branch solved for: the knee bends as knee_bend says, the hip lies above
/// the ankle along the rolled foot's z (|ankle roll| < π/2) and |hip roll| < π/2.
/// Invariant: the geometry has thigh > 0 and shank > 0.
template <class Scalar_> class SixDofLegIk {
 public:
  using Scalar = Scalar_;
  using Configuration = Vec<Scalar_, 6>;
  using Result = LegIkResult<Scalar_, 6>;

  explicit SixDofLegIk(const SixDofLegGeometry<Scalar_>& g) : g_(g) {
    for (int k = 0; k < 6; ++k) {
      lower_(k) = g.limits[static_cast<std::size_t>(k)].lower;
      upper_(k) = g.limits[static_cast<std::size_t>(k)].upper;
    }
    safe_ = Configuration::Zero().cwiseMax(lower_).cwiseMin(upper_);
  }

  /// X_TorsoSole: the target sole pose in the torso frame. Never NaN out.
  Result solve(const Pose<Scalar_>& X_TorsoSole, LegIkMode mode = LegIkMode::exact) const noexcept {
    using S = Scalar_;
    Result res;
    res.q = safe_;
    res.clamped = mode == LegIkMode::nearest;
    if (!legkit::detail::all_finite(X_TorsoSole.R) || !legkit::detail::all_finite(X_TorsoSole.p)) return res;
    const Mat3<S>& R = X_TorsoSole.R;
    const Vec3<S> p_TorsoAnkle = X_TorsoSole.p - R * vec(g_.ankle_to_sole);
    Vec3<S> r = R.transpose() * (vec(g_.hip) - p_TorsoAnkle);  // hip from the ankle, foot frame
    const S sum = g_.thigh + g_.shank, diff = std::abs(g_.thigh - g_.shank);
    if (g_.hip_pitch_offset != S(0)) {
      // The offset turns with the yaw: solve, move the hip, solve again. Each pass
      // shrinks the yaw error by about offset / leg length (OP3: 4e-4).
      for (int pass = 0; pass < 2; ++pass) {
        angles(R, on_shell(r, diff, sum), res.q);
        const S yaw = S(g_.axis_sign[0]) * res.q(LEG_HIP_YAW);
        const Vec3<S> p_TorsoHip = vec(g_.hip) + g_.hip_pitch_offset * Vec3<S>(std::cos(yaw), std::sin(yaw), S(0));
        r = R.transpose() * (p_TorsoHip - p_TorsoAnkle);
      }
    }
    const S C = r.norm();
    const S slack = S(8) * std::numeric_limits<S>::epsilon();
    res.status = LegIkStatus::ok;
    if (C > sum * (S(1) + slack)) res.status = LegIkStatus::too_far;
    if (!(C > slack * sum) || C < diff * (S(1) - slack)) res.status = LegIkStatus::too_near;
    if (res.ok()) {
      angles(R, r, res.q);
      for (int k = 0; k < 6 && res.ok(); ++k)
        if (!legkit::detail::snap_into(res.q(k), lower_(k), upper_(k), legkit::detail::limit_slack<S>())) {
          res.status = LegIkStatus::joint_limit;
          res.joint = k;
        }
      if (res.ok()) {
        res.clamped = false;
        return res;
      }
    }
    if (mode == LegIkMode::exact) {
      res.q = safe_;
      return res;
    }
    // Nearest: move the ankle along the hip-ankle line onto the reach shell
    // (the nearest reachable point with the foot's orientation kept, ignoring
    // limits), then clamp the angles; `joint` names the first clamped joint.
    angles(R, on_shell(r, diff, sum), res.q);
    for (int k = 0; k < 6; ++k) {
      const S clamped = legkit::detail::clamp(res.q(k), lower_(k), upper_(k));
      if (clamped != res.q(k) && res.joint < 0 && res.status != LegIkStatus::joint_limit) res.joint = k;
      res.q(k) = clamped;
    }
    return res;
  }

  const SixDofLegGeometry<Scalar_>& geometry() const noexcept { return g_; }
  const Configuration& lower() const noexcept { return lower_; }
  const Configuration& upper() const noexcept { return upper_; }

 private:
  using S = Scalar_;
  static Vec3<S> vec(const std::array<S, 3>& a) noexcept { return Vec3<S>(a[0], a[1], a[2]); }

  /// r moved along itself into the reach shell [lo, hi] (straight up if r = 0).
  static Vec3<S> on_shell(const Vec3<S>& r, const S& lo, const S& hi) noexcept {
    const S C = r.norm(), C_near = legkit::detail::clamp(C, lo, hi);
    return C > S(0) ? Vec3<S>(r * (C_near / C)) : Vec3<S>(S(0), S(0), C_near);
  }

  /// Angles for the hip at r from the ankle (foot frame) and foot rotation R;
  /// |r| must lie in [|thigh − shank|, thigh + shank] up to rounding.
  void angles(const Mat3<S>& R, const Vec3<S>& r, Configuration& q) const noexcept {
    using std::atan2; using std::hypot; using std::sqrt;
    const S lt = g_.thigh, ls = g_.shank, C2 = r.squaredNorm();
    // Knee by the half-angle form: well-conditioned at the straight leg, where acos is not.
    const S out = (lt + ls) * (lt + ls) - C2, in = C2 - (lt - ls) * (lt - ls);
    const S knee = S(2 * g_.knee_bend) * atan2(sqrt(out > S(0) ? out : S(0)), sqrt(in > S(0) ? in : S(0)));
    const S ankle_roll = atan2(r.y(), r.z());
    const S psi = atan2(-r.x(), hypot(r.y(), r.z()));  // the hip-ankle line's tilt in the shank plane
    const S ankle_pitch = psi - atan2(lt * std::sin(knee), lt * std::cos(knee) + ls);
    const Mat3<S> R_hip = R * rot_x(-ankle_roll) * rot_y(-(knee + ankle_pitch));  // = Rz·Rx·Ry of the hip
    const S c_roll = hypot(R_hip(0, 1), R_hip(1, 1));
    const S th[6] = {atan2(-R_hip(0, 1), R_hip(1, 1)), atan2(R_hip(2, 1), c_roll), atan2(-R_hip(2, 0), R_hip(2, 2)),
                     knee, ankle_pitch, ankle_roll};
    for (int k = 0; k < 6; ++k)
      q(k) = legkit::detail::wrap_near(S(g_.axis_sign[static_cast<std::size_t>(k)]) * th[k],
                                       S(0.5) * (lower_(k) + upper_(k)));
  }

  SixDofLegGeometry<Scalar_> g_;
  Configuration lower_ = Configuration::Zero(), upper_ = Configuration::Zero(), safe_ = Configuration::Zero();
};

}  // namespace legkit
