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
    // Issue 13 finding 7: a matrix that is no rotation (2·R, a shear) is refused, not solved.
    {
      const Mat3<S> E = X_TorsoSole.R.transpose() * X_TorsoSole.R - Mat3<S>::Identity();
      using std::sqrt;
      if (!(E.cwiseAbs().maxCoeff() <= sqrt(std::numeric_limits<S>::epsilon())) || !(X_TorsoSole.R.determinant() > S(0))) {
        res.status = LegIkStatus::not_a_rotation;
        return res;
      }
    }
    const Mat3<S>& R = X_TorsoSole.R;
    // Issue 13 finding 3: a target far beyond any reach (up to the largest
    // finite numbers) is moved, along its direction from the hip, to 10^3 leg
    // lengths before any arithmetic can overflow; it stays too far.
    Vec3<S> p_target = X_TorsoSole.p;
    const Vec3<S> hip = vec(g_.hip);
    const S far = S(1000) * (g_.thigh + g_.shank);
    const Vec3<S> d = p_target - hip;  // may overflow to inf: then scale first
    const S big = (p_target.cwiseAbs().maxCoeff() > hip.cwiseAbs().maxCoeff() ? p_target.cwiseAbs().maxCoeff()
                                                                                 : hip.cwiseAbs().maxCoeff());
    if (!legkit::detail::all_finite(d) || big > far) {
      // No overflow: both terms are at most 1 (detail::quotient: on NEON a
      // packet division would go through 1/big, subnormal, flushed to zero).
      const Vec3<S> ds = legkit::detail::quotient(p_target, big) - legkit::detail::quotient(hip, big);
      const S n = ds.norm();
      if (!(n > S(0)) || !legkit::detail::is_finite(n)) return res;  // invalid_input: no direction
      if (!legkit::detail::all_finite(d) || d.norm() > far) p_target = hip + ds * (far / n);
    }
    const Vec3<S> p_TorsoAnkle = p_target - R * vec(g_.ankle_to_sole);
    const Vec3<S> r0 = R.transpose() * (vec(g_.hip) - p_TorsoAnkle);  // hip from the ankle, foot frame
    Vec3<S> r = r0;
    const S sum = g_.thigh + g_.shank, diff = std::abs(g_.thigh - g_.shank);
    if (g_.hip_pitch_offset != S(0)) {
      // The offset turns with the yaw, and the yaw depends only on the hip's
      // y axis, R·Rx(−ankle roll)·e_y ∝ R·(0, r_z, −r_y): move the hip by the
      // offset along that yaw, repeat. Each pass shrinks the hip's error by about
      // offset / leg length (OP3: 5e-4, so three take 1e-4 m below 1e-14 m).
      for (int pass = 0; pass < 3; ++pass) {
        const S yx = R(0, 1) * r.z() - R(0, 2) * r.y(), yy = R(1, 1) * r.z() - R(1, 2) * r.y();
        const S n2 = yx * yx + yy * yy;
        if (!(n2 > S(0))) break;
        const S k = g_.hip_pitch_offset / std::sqrt(n2);  // r = r0 + Rᵀ·offset·(cos yaw, sin yaw, 0)
        r = r0 + k * (yy * R.row(0).transpose() - yx * R.row(1).transpose());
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
    if (!legkit::detail::all_finite(res.q)) res.q = safe_;  // never NaN out, whatever the rounding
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
    using std::atan2; using std::sqrt;
    const S lt = g_.thigh, ls = g_.shank, C2 = r.squaredNorm(), bend = S(g_.knee_bend);
    // Knee by the half-angle form, tan(knee/2) = √out/√in: well-conditioned at
    // the straight leg, where acos is not; its sine and cosine follow without trig.
    const S out = std::max(S(0), (lt + ls) * (lt + ls) - C2), in = std::max(S(0), C2 - (lt - ls) * (lt - ls));
    const S s_out = sqrt(out), s_in = sqrt(in), den = out + in;  // den = 4·lt·ls on the shell
    const S knee = bend * S(2) * atan2(s_out, s_in);
    const S s3 = den > S(0) ? bend * S(2) * s_out * s_in / den : S(0), c3 = den > S(0) ? (in - out) / den : S(1);
    // Ankle roll turns the hip into the foot's xz-plane.
    const S rho = sqrt(r.y() * r.y() + r.z() * r.z());
    const S c5 = rho > S(0) ? r.z() / rho : S(1), s5 = rho > S(0) ? r.y() / rho : S(0);
    // Ankle pitch: the hip-ankle line's tilt (ρ, −r_x) minus the knee triangle's (lt·c3 + ls, lt·s3).
    const S ax = rho, ay = -r.x(), bx = lt * c3 + ls, by = lt * s3;
    const S cr = bx * ay - by * ax, dt = bx * ax + by * ay, n4 = sqrt(cr * cr + dt * dt);
    const S c4 = n4 > S(0) ? dt / n4 : S(1), s4 = n4 > S(0) ? cr / n4 : S(0);
    // The hip: R_hip = R·Rx(−ankle roll)·Ry(−(knee + ankle pitch)) = Rz(yaw)·Rx(roll)·Ry(pitch).
    Mat3<S> M = R;
    legkit::detail::post_rotate<Axis::X>(M, c5, -s5);
    legkit::detail::post_rotate<Axis::Y>(M, c3 * c4 - s3 * s4, -(s3 * c4 + c3 * s4));
    const S th[6] = {atan2(-M(0, 1), M(1, 1)), atan2(M(2, 1), sqrt(M(0, 1) * M(0, 1) + M(1, 1) * M(1, 1))),
                     atan2(-M(2, 0), M(2, 2)), knee, atan2(cr, dt), atan2(r.y(), r.z())};
    for (int k = 0; k < 6; ++k) {
      q(k) = S(g_.axis_sign[static_cast<std::size_t>(k)]) * th[k];
      if (q(k) < lower_(k) || q(k) > upper_(k)) q(k) = legkit::detail::wrap_near(q(k), S(0.5) * (lower_(k) + upper_(k)));
    }
  }

  SixDofLegGeometry<Scalar_> g_;
  Configuration lower_ = Configuration::Zero(), upper_ = Configuration::Zero(), safe_ = Configuration::Zero();
};

}  // namespace legkit
