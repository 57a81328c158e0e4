// Geometric IK of the FUmanoid parallelogram leg (thesis §5.1; digest §3.1
// with its errata): sole position relative to the hip and foot yaw -> the leg's
// seven angles with the sole level, and an exact nearest-reachable-point mode.
#pragma once

#include "legkit/core/policy_status.hpp"
#include "legkit/ik/leg_ik_result.hpp"
#include "legkit/robots/fumanoid.hpp"

namespace legkit::fumanoid {

template <class Scalar_> struct LegIkOptions {
  /// HIP_PITCH is held here (rad) and FOOT_PITCH at −hip_pitch, so the sole stays
  /// level (thesis §5.1 holds both constant; 0 = upright torso).
  Scalar_ hip_pitch = Scalar_(0);
  /// Thesis §5.1: the larger x_S. Generalised: the knee lies in front of the
  /// hip-ankle line (KNEE_BOTTOM − KNEE_TOP in [0, π]); false: behind it.
  bool knee_forward = true;
  LegIkMode mode = LegIkMode::exact;
};

/// The solver for one leg, built from the same numbers as leg_geometry().
/// Frames: REP-103, torso axes. The hip is the point where the HIP_ROLL and
/// HIP_PITCH axes cross, p_TorsoHip() = (0, ±hip_offset_y, −hip_yaw_to_roll);
/// the sole is the chain's tip. The result's sole orientation is Rz(yaw).
/// Internally the sagittal problem uses the thesis' z-down leg frame.
template <class Scalar_> class LegIk {
 public:
  using Scalar = Scalar_;
  using Result = LegIkResult<Scalar_, LEG_DOF>;
  using Configuration = Vec<Scalar_, LEG_DOF>;

  explicit LegIk(Side side, const LegDimensions<Scalar_>& d = {}, const LegLimits<Scalar_>& l = {})
      : d_(d) {
    const auto g = leg_geometry<Scalar_>(side, d, LegMasses<Scalar_>{}, l);
    for (std::size_t i = 0; i < LegChain::n_joints; ++i) {
      const int k = LegChain::dof_index[i];
      if (k >= 0) {
        lower_(k) = g.joints[i].limits.lower;
        upper_(k) = g.joints[i].limits.upper;
      }
    }
    p_TorsoHip_ = Vec3<Scalar_>(Scalar_(0), g.joints[0].origin.y, -d.hip_yaw_to_roll);
    safe_ = Configuration::Zero().cwiseMax(lower_).cwiseMin(upper_);
    check_ = check_limits();
  }

  /// The limits checked once (issue 13, finding 12): each ordered and not NaN,
  /// and the coupled pairs able to hold together — the sole stays level, so
  /// FOOT_ROLL = −HIP_ROLL and FOOT_PITCH = −HIP_PITCH need a common angle.
  /// A solver that fails it answers every call with invalid_input and the
  /// safe pose. Cost: O(1).
  [[nodiscard]] ConfigCheck check() const noexcept { return check_; }

  /// Beyond ±64π a yaw has lost its meaning in float (its ulp passes 1e-5 rad)
  /// and wrapping it is no longer exact: refused as invalid_input (finding 8).
  static constexpr double max_abs_yaw_rad = 64.0 * 3.14159265358979323846;

  /// p_HipSole: the sole relative to the hip, torso axes (m); yaw: foot yaw (rad).
  Result solve(const Vec3<Scalar_>& p_HipSole, const Scalar_& yaw,
               const LegIkOptions<Scalar_>& o = {}) const noexcept {
    Result r;
    r.q = safe_;
    if (!check_.ok() || !legkit::detail::all_finite(p_HipSole) || !legkit::detail::is_finite(yaw) ||
        !legkit::detail::is_finite(o.hip_pitch) || !(std::abs(double(yaw)) <= max_abs_yaw_rad)) {
      r.clamped = o.mode == LegIkMode::nearest;
      return r;  // invalid_input, q the safe pose
    }
    r.status = exact(p_HipSole, yaw, o, r.q, r.joint);
    if (r.ok() || o.mode == LegIkMode::exact) {
      if (!r.ok()) r.q = safe_;
      return r;
    }
    nearest(p_HipSole, yaw, o, r.q);
    r.clamped = true;
    return r;
  }

  /// The same with the sole given in the torso frame.
  Result solve_torso(const Vec3<Scalar_>& p_TorsoSole, const Scalar_& yaw,
                     const LegIkOptions<Scalar_>& o = {}) const noexcept {
    return solve(p_TorsoSole - p_TorsoHip_, yaw, o);
  }

  const Vec3<Scalar_>& p_TorsoHip() const noexcept { return p_TorsoHip_; }
  const Configuration& lower() const noexcept { return lower_; }
  const Configuration& upper() const noexcept { return upper_; }

 private:
  using S = Scalar_;

  /// The sagittal target in the thesis' leg frame, after roll and hip pitch:
  /// x forward, z down, from the hip pitch axis to the ankle minus the knee piece.
  struct Sagittal {
    S x, z;
  };

  /// Yawed and rolled: u = Rz(−yaw)·(ankle − hip), roll angle and leg length in the roll plane.
  Vec3<S> ankle_in_yaw_frame(const Vec3<S>& p_HipSole, const S& yaw) const noexcept {
    using std::cos; using std::sin;
    const S c = cos(yaw), s = sin(yaw);
    const Vec3<S> a(p_HipSole.x(), p_HipSole.y(), p_HipSole.z() + d_.ankle_to_sole);
    return Vec3<S>(c * a.x() + s * a.y(), -s * a.x() + c * a.y(), a.z());  // erratum: y2 has the minus
  }

  /// w = (x_w, 0, −down) in the rolled frame turned back by the hip pitch.
  Sagittal sagittal(const S& x_w, const S& down, const S& hip_pitch) const noexcept {
    using std::cos; using std::sin;
    const S c = cos(hip_pitch), s = sin(hip_pitch);
    return {c * x_w + s * down, c * down - s * x_w - d_.knee};
  }

  /// Thesis §5.1 step 5: the knee where the thigh circle around the hip meets
  /// the shank circle around t (errata: the pq-formula, here in the form that
  /// stays finite when t lies level with the hip), then KNEE_TOP/KNEE_BOTTOM
  /// in the library's zero convention (fumanoid.hpp).
  LegIkStatus knee(const Sagittal& t, bool forward, S& q_top, S& q_bottom) const noexcept {
    using std::abs; using std::atan2; using std::sqrt;
    const S lt = d_.thigh, lb = d_.shank;
    const S d2 = t.x * t.x + t.z * t.z, d = sqrt(d2);
    const S sum = lt + lb, diff = abs(lt - lb);
    const S slack = S(8) * std::numeric_limits<S>::epsilon();  // rounding at the boundary counts as on it
    if (d > sum * (S(1) + slack)) return LegIkStatus::too_far;
    if (!(d > slack * sum) || d < diff * (S(1) - slack)) return LegIkStatus::too_near;
    const S a = (lt * lt - lb * lb + d2) / (S(2) * d);
    const S h2 = (sum * sum - d2) * (d2 - diff * diff) / (S(4) * d2);  // ≥ 0 up to rounding
    const S h = h2 > S(0) ? sqrt(h2) : S(0);
    const S cx = t.x / d, cz = t.z / d, side = forward ? S(1) : S(-1);
    const S x_S = a * cx + side * h * cz, z_S = a * cz - side * h * cx;
    q_top = atan2(-x_S, z_S);
    q_bottom = atan2(-(t.x - x_S), t.z - z_S);
    return LegIkStatus::ok;
  }

  LegIkStatus exact(const Vec3<S>& p, const S& yaw, const LegIkOptions<S>& o, Configuration& q,
                    int& joint) const noexcept {
    using std::atan2;
    q(HIP_YAW) = legkit::detail::wrap_near(yaw, S(0.5) * (lower_(HIP_YAW) + upper_(HIP_YAW)));
    const Vec3<S> u = ankle_in_yaw_frame(p, q(HIP_YAW));
    const S L = std::sqrt(u.y() * u.y() + u.z() * u.z());
    if (!(L > S(0))) return LegIkStatus::too_near;
    q(HIP_ROLL) = atan2(u.y(), -u.z());
    q(FOOT_ROLL) = -q(HIP_ROLL);
    q(HIP_PITCH) = o.hip_pitch;
    q(FOOT_PITCH) = -o.hip_pitch;
    const LegIkStatus s = knee(sagittal(u.x(), L, o.hip_pitch), o.knee_forward, q(KNEE_TOP), q(KNEE_BOTTOM));
    if (s != LegIkStatus::ok) return s;
    for (int k = 0; k < LEG_DOF; ++k)
      if (!legkit::detail::snap_into(q(k), lower_(k), upper_(k), legkit::detail::limit_slack<S>())) {
        joint = k;
        return LegIkStatus::joint_limit;
      }
    return LegIkStatus::ok;
  }

  /// Nearest point of the arc c + r·e(θ), θ in [lo, hi], e(θ) = (−sin θ, cos θ)
  /// (x forward, z down), to t; updates best if nearer.
  struct Candidate {
    S dist2, top, bottom;
  };
  static void arc(const Sagittal& t, S cx, S cz, S r, S lo, S hi, int which, S fixed, Candidate& best) noexcept {
    using std::atan2; using std::cos; using std::sin;
    if (lo > hi) return;
    const S dx = t.x - cx, dz = t.z - cz;
    const S theta0 = r < S(0) ? atan2(dx, -dz) : atan2(-dx, dz);
    const S theta = legkit::detail::clamp(legkit::detail::wrap_near(theta0, S(0.5) * (lo + hi)), lo, hi);
    const S ex = cx - r * sin(theta) - t.x, ez = cz + r * cos(theta) - t.z;
    const S d2 = ex * ex + ez * ez;
    if (d2 < best.dist2) {
      best.dist2 = d2;
      best.top = which == 0 ? fixed : theta;  // 0: KNEE_TOP fixed, 1: KNEE_BOTTOM fixed, 2: δ fixed
      best.bottom = which == 1 ? fixed : (which == 0 ? theta : theta + fixed);
    }
  }

  /// The point of the knee branch's joint-space polygon (limit box ∩ the
  /// branch strip KNEE_BOTTOM − KNEE_TOP in [δlo, δhi]) whose image is nearest
  /// to t: the nearest point lies on the image of the polygon's edges.
  void nearest_knee(const Sagittal& t, bool forward, S& q_top, S& q_bottom) const noexcept {
    using std::cos; using std::sin;
    if (knee(t, forward, q_top, q_bottom) == LegIkStatus::ok &&
        legkit::detail::snap_into(q_top, lower_(KNEE_TOP), upper_(KNEE_TOP), legkit::detail::limit_slack<S>()) &&
        legkit::detail::snap_into(q_bottom, lower_(KNEE_BOTTOM), upper_(KNEE_BOTTOM), legkit::detail::limit_slack<S>()))
      return;
    const S lt = d_.thigh, lb = d_.shank, pi = pi_v<S>;
    const S dlo = forward ? S(0) : -pi, dhi = forward ? pi : S(0);
    const S lo3 = lower_(KNEE_TOP), hi3 = upper_(KNEE_TOP), lo5 = lower_(KNEE_BOTTOM), hi5 = upper_(KNEE_BOTTOM);
    Candidate best{std::numeric_limits<S>::infinity(), safe_(KNEE_TOP), safe_(KNEE_BOTTOM)};
    for (const S q3 : {lo3, hi3})  // KNEE_TOP at a limit: the shank circle around the knee
      arc(t, -lt * sin(q3), lt * cos(q3), lb, std::max(lo5, q3 + dlo), std::min(hi5, q3 + dhi), 0, q3, best);
    for (const S q5 : {lo5, hi5})  // KNEE_BOTTOM at a limit: the thigh circle, shifted
      arc(t, -lb * sin(q5), lb * cos(q5), lt, std::max(lo3, q5 - dhi), std::min(hi3, q5 - dlo), 1, q5, best);
    for (const S delta : {dlo, dhi})  // branch edges: straight (δ = 0) or folded (δ = ±π) leg
      arc(t, S(0), S(0), lt + lb * cos(delta), std::max(lo3, lo5 - delta), std::min(hi3, hi5 - delta), 2,
          delta, best);
    q_top = legkit::detail::clamp(best.top, lo3, hi3);
    q_bottom = legkit::detail::clamp(best.bottom, lo5, hi5);
  }

  /// Nearest mode: yaw and hip pitch clamped, the roll clamped to the angle
  /// nearest the target's (exact while the ankle is below the roll axis), then
  /// the nearest point of the sagittal workspace on the chosen knee branch.
  void nearest(const Vec3<S>& p, const S& yaw, const LegIkOptions<S>& o, Configuration& q) const noexcept {
    using std::atan2; using std::cos; using std::max; using std::min;
    const S mid = S(0.5) * (lower_(HIP_YAW) + upper_(HIP_YAW));
    q(HIP_YAW) = legkit::detail::clamp(legkit::detail::wrap_near(yaw, mid), lower_(HIP_YAW), upper_(HIP_YAW));
    q(HIP_PITCH) = legkit::detail::clamp(o.hip_pitch, max(lower_(HIP_PITCH), -upper_(FOOT_PITCH)),
                                 min(upper_(HIP_PITCH), -lower_(FOOT_PITCH)));
    q(FOOT_PITCH) = -q(HIP_PITCH);
    const Vec3<S> u = ankle_in_yaw_frame(p, q(HIP_YAW));
    const S L = std::sqrt(u.y() * u.y() + u.z() * u.z());
    const S roll_target = L > S(0) ? atan2(u.y(), -u.z()) : S(0);
    q(HIP_ROLL) = legkit::detail::clamp(roll_target, max(lower_(HIP_ROLL), -upper_(FOOT_ROLL)),
                                min(upper_(HIP_ROLL), -lower_(FOOT_ROLL)));
    q(FOOT_ROLL) = -q(HIP_ROLL);
    const S down = L * cos(roll_target - q(HIP_ROLL));
    nearest_knee(sagittal(u.x(), down, q(HIP_PITCH)), o.knee_forward, q(KNEE_TOP), q(KNEE_BOTTOM));
  }

  ConfigCheck check_limits() const noexcept {
    legkit::detail::ConfigChecker c;
    for (int k = 0; k < LEG_DOF; ++k)
      c.require(!std::isnan(double(lower_(k))) && !std::isnan(double(upper_(k))), ConfigError::not_finite, "limits")
          .require(lower_(k) <= upper_(k), ConfigError::unordered, "limits");
    using std::max; using std::min;
    c.require(max(lower_(HIP_ROLL), -upper_(FOOT_ROLL)) <= min(upper_(HIP_ROLL), -lower_(FOOT_ROLL)),
              ConfigError::unordered, "hip_roll / foot_roll");
    c.require(max(lower_(HIP_PITCH), -upper_(FOOT_PITCH)) <= min(upper_(HIP_PITCH), -lower_(FOOT_PITCH)),
              ConfigError::unordered, "hip_pitch / foot_pitch");
    return c.result();
  }

  ConfigCheck check_{};
  LegDimensions<Scalar_> d_;
  Configuration lower_ = Configuration::Zero(), upper_ = Configuration::Zero(), safe_ = Configuration::Zero();
  Vec3<Scalar_> p_TorsoHip_ = Vec3<Scalar_>::Zero();
};

}  // namespace legkit::fumanoid
