// Closed-form leg IK generated from the chain type. LegIk<Chain, S> picks its
// solver family at compile time from the chain's joint kinds and axes, takes
// every number from the chain's own ChainGeometry, measures at construction
// how far the real chain departs from the family's assumptions (LegIkFit),
// and checks every answer on the real chain's FK before calling it ok.
//
// Families:
//  - six_dof: six revolute joints (fixed placements anywhere): hip yaw-roll-
//    pitch (Z X Y), pitch-roll-yaw (Y X Z) or roll-pitch-yaw (X Y Z), knee
//    pitch (Y), ankle pitch-roll (Y X) or roll-pitch (X Y); any axis signs,
//    placement rotations and mirrored legs (the numbers are the geometry's).
//    Solved in product-of-exponentials form with the Paden-Kahan subproblems
//    on the chain's axes at q = 0 (Murray, Li, Sastry, "A Mathematical
//    Introduction to Robotic Manipulation", 1994, §3.3): knee by the distance
//    hip-ankle (subproblem 3), ankle by two rotations about their crossing
//    (subproblem 2), hip by the remaining rotation (subproblems 2 and 1); up to
//    8 branches. Exact where the hip axes meet in one point and the ankle axes
//    cross; otherwise that is the seed of bounded Newton steps on the exact
//    chain (newton_refine.hpp).
//  - fumanoid: the FUmanoid parallelogram leg (thesis §5.1), the existing
//    fumanoid::LegIk, its dimensions read from the geometry; where the
//    geometry departs from that leg's parametrisation, the closed form seeds
//    solve_ik on the exact chain with HIP_PITCH locked.
// Any other chain fails to compile with a message that names solve_ik.
#pragma once

#include "legkit/chain/numeric_ik.hpp"
#include "legkit/ik/fumanoid_leg_ik.hpp"
#include "legkit/ik/leg_ik_result.hpp"
#include "legkit/ik/newton_refine.hpp"

#include <array>
#include <type_traits>

namespace legkit {

enum class LegIkFamily { none, six_dof, fumanoid };

namespace detail {

/// The axes (in the chain type's joint frames) of the degrees of freedom, or
/// an empty list if some DoF joint is not a plain revolute joint.
template <class Chain_> constexpr std::array<Axis, (Chain_::dof > 0 ? Chain_::dof : 1)> dof_axes() noexcept {
  std::array<Axis, (Chain_::dof > 0 ? Chain_::dof : 1)> a{};
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    const auto one = [&](auto Ic) {
      constexpr std::size_t i = decltype(Ic)::value;
      using J = typename Chain_::template joint<i>;
      if constexpr (J::kind == JointKind::revolute) a[static_cast<std::size_t>(Chain_::dof_index[i])] = J::axis;
    };
    (one(std::integral_constant<std::size_t, I>{}), ...);
  }(std::make_index_sequence<Chain_::n_joints>{});
  return a;
}

template <class Chain_> constexpr bool all_dof_revolute() noexcept {
  for (std::size_t i = 0; i < Chain_::n_joints; ++i)
    if (Chain_::kinds[i] != JointKind::fixed && Chain_::kinds[i] != JointKind::revolute) return false;
  return true;
}

template <class Chain_> constexpr LegIkFamily leg_ik_family() noexcept {
  if constexpr (std::is_same_v<Chain_, fumanoid::LegChain>) {
    return LegIkFamily::fumanoid;
  } else if constexpr (Chain_::dof == 6 && all_dof_revolute<Chain_>()) {
    constexpr auto a = dof_axes<Chain_>();
    constexpr Axis X = Axis::X, Y = Axis::Y, Z = Axis::Z;
    const bool hip = (a[0] == Z && a[1] == X && a[2] == Y) || (a[0] == Y && a[1] == X && a[2] == Z) ||
                     (a[0] == X && a[1] == Y && a[2] == Z);
    const bool knee = a[3] == Y;
    const bool ankle = (a[4] == Y && a[5] == X) || (a[4] == X && a[5] == Y);
    return hip && knee && ankle ? LegIkFamily::six_dof : LegIkFamily::none;
  } else {
    return LegIkFamily::none;
  }
}

/// Rotation about the unit axis w by the angle of cosine c and sine s (Rodrigues).
template <class S> Mat3<S> axis_rotation(const Vec3<S>& w, const S& c, const S& s) noexcept {
  const S v = S(1) - c;
  Mat3<S> R;
  R << c + w.x() * w.x() * v, w.x() * w.y() * v - w.z() * s, w.x() * w.z() * v + w.y() * s,
      w.y() * w.x() * v + w.z() * s, c + w.y() * w.y() * v, w.y() * w.z() * v - w.x() * s,
      w.z() * w.x() * v - w.y() * s, w.z() * w.y() * v + w.x() * s, c + w.z() * w.z() * v;
  return R;
}

/// An angle with its cosine and sine (one atan2, no further trigonometry).
template <class S> struct Turn {
  S angle{}, c{1}, s{};
};

/// Paden-Kahan 1: the turn about unit w (through the origin) taking u onto v
/// (their components normal to w).
template <class S> Turn<S> pk_rotate_onto(const Vec3<S>& w, const Vec3<S>& u, const Vec3<S>& v) noexcept {
  using std::atan2; using std::sqrt;
  const Vec3<S> un = u - w * w.dot(u), vn = v - w * w.dot(v);
  const S y = w.dot(un.cross(vn)), x = un.dot(vn), r = sqrt(x * x + y * y);
  Turn<S> t;
  t.angle = atan2(y, x);
  if (r > S(0)) {
    t.c = x / r;
    t.s = y / r;
  }
  return t;
}

/// Paden-Kahan 2: turns (t1, t2) with Rot(w1, t1)·Rot(w2, t2)·u = v, axes
/// through the origin and not parallel; both branches (sign ±). Returns false
/// if |u| ≠ |v| so far that no solution exists; a small miss (rounding, or an
/// idealised chain) is closed by the nearest intermediate vector.
template <class S>
bool pk_two_rotations(const Vec3<S>& w1, const Vec3<S>& w2, const Vec3<S>& u, const Vec3<S>& v, S slack,
                      std::array<Turn<S>, 2>& t1, std::array<Turn<S>, 2>& t2) noexcept {
  using std::sqrt;
  const S a = w1.dot(w2), den = a * a - S(1);
  const Vec3<S> n = w1.cross(w2);
  const S n2 = n.squaredNorm();
  if (!(n2 > S(0))) return false;
  const S alpha = (a * w2.dot(u) - w1.dot(v)) / den;
  const S beta = (a * w1.dot(v) - w2.dot(u)) / den;
  S g2 = (u.squaredNorm() - alpha * alpha - beta * beta - S(2) * alpha * beta * a) / n2;
  if (g2 < S(0)) {
    if (g2 < -slack) return false;
    g2 = S(0);
  }
  const S g = sqrt(g2);
  for (int b = 0; b < 2; ++b) {
    const Vec3<S> c = alpha * w1 + beta * w2 + (b == 0 ? g : -g) * n;
    t2[static_cast<std::size_t>(b)] = pk_rotate_onto(w2, u, c);
    t1[static_cast<std::size_t>(b)] = pk_rotate_onto(w1, c, v);
  }
  return true;
}

/// The point nearest (least squares) to the lines (p_i, w_i), and its largest
/// distance to one of them.
template <class S, std::size_t N>
Vec3<S> nearest_point(const std::array<Vec3<S>, N>& p, const std::array<Vec3<S>, N>& w, S& miss) noexcept {
  Mat3<S> A = Mat3<S>::Zero();
  Vec3<S> b = Vec3<S>::Zero();
  for (std::size_t i = 0; i < N; ++i) {
    const Mat3<S> P = Mat3<S>::Identity() - w[i] * w[i].transpose();
    A += P;
    b += P * p[i];
  }
  const Vec3<S> x = A.ldlt().solve(b);
  miss = S(0);
  for (std::size_t i = 0; i < N; ++i) {
    const Vec3<S> d = x - p[i];
    const S dist = (d - w[i] * w[i].dot(d)).norm();
    miss = dist > miss ? dist : miss;
  }
  return x;
}

/// Whether R is a rotation to within tol (orthonormal, det +1) and finite.
template <class S> bool is_rotation_matrix(const Mat3<S>& R, const S& tol) noexcept {
  if (!all_finite(R)) return false;
  const Mat3<S> E = R.transpose() * R - Mat3<S>::Identity();
  return E.cwiseAbs().maxCoeff() <= tol && R.determinant() > S(0);
}

/// Orthonormality slack of a target rotation: √ε (1.5e-8 double, 3.5e-4 float).
template <class S> S rotation_slack() noexcept {
  using std::sqrt;
  return sqrt(std::numeric_limits<S>::epsilon());
}

/// The verification tolerance of a leg IK answer on the exact chain, m and rad:
/// 1e-12 in double, 50 ulp (6e-6) in float (FK rounding of a 0.3 m leg).
template <class S> S leg_ik_tolerance() noexcept {
  const S t = S(50) * std::numeric_limits<S>::epsilon();
  return t > S(1e-12) ? t : S(1e-12);
}

}  // namespace detail

/// How far the real chain departs from its family's assumptions, measured at
/// construction (m): `exact` when the departure is at rounding level, so the
/// closed form is the answer; otherwise answers take Newton steps on the chain.
template <class Scalar_> struct LegIkFit {
  LegIkFamily family = LegIkFamily::none;
  bool valid = false;      ///< the geometry can be solved (finite, non-degenerate axes); else every call fails
  bool exact = false;      ///< departure at rounding level: the closed form alone meets the tolerance
  Scalar_ hip_axes_miss{};    ///< six_dof: largest distance of a hip axis from the hip point
  Scalar_ ankle_axes_miss{};  ///< six_dof: largest distance of an ankle axis from the ankle point
  Scalar_ offsets_miss{};     ///< fumanoid: largest placement/bar number outside the §5.1 parametrisation
};

/// A leg IK answer with its check on the real chain.
template <class Scalar_, int Dof> struct LegIkSolution : LegIkResult<Scalar_, Dof> {
  Scalar_ position_error{};  ///< m, real chain FK of q against the target (ok: ≤ tolerance)
  Scalar_ rotation_error{};  ///< rad
  int newton_steps = 0;      ///< Newton (or LM) steps taken on the exact chain
};

template <class Chain_, class Scalar_, LegIkFamily F = detail::leg_ik_family<Chain_>()> class LegIk {
  static_assert(F != LegIkFamily::none,
                "LegIk: this chain is of no supported closed-form family (six revolute joints: hip Z-X-Y, "
                "Y-X-Z or X-Y-Z, knee Y, ankle Y-X or X-Y; or fumanoid::LegChain). Use solve_ik "
                "(legkit/chain/numeric_ik.hpp) for it.");
};

/// The six-revolute family (see the file comment).
/// Invariant: fit() is measured; q of every result is finite and inside the limits.
/// Holds an FK workspace: one instance per thread.
template <class Chain_, class Scalar_> class LegIk<Chain_, Scalar_, LegIkFamily::six_dof> {
 public:
  using Scalar = Scalar_;
  using Configuration = Vec<Scalar_, 6>;
  using Result = LegIkSolution<Scalar_, 6>;

  /// q_reference: the branch chosen when several are inside the limits is the
  /// one nearest to it (default: the zero pose clamped into the limits).
  template <class G>
  explicit LegIk(const ChainGeometry<Chain_, G>& g, const Configuration& q_reference = Configuration::Zero())
      : LegIk(Model<Chain_, Scalar_>(g), q_reference) {}

  explicit LegIk(const Model<Chain_, Scalar_>& model, const Configuration& q_reference = Configuration::Zero())
      : model_(model) {
    using S = Scalar_;
    safe_ = model_.clamp(Configuration::Zero());
    reference_ = model_.clamp(q_reference);
    fit_.family = LegIkFamily::six_dof;
    forward_kinematics(model_, data_, Configuration::Zero());
    for (int k = 0; k < 6; ++k) {
      const std::size_t i = Chain_::joint_of_dof[static_cast<std::size_t>(k)];
      w_[static_cast<std::size_t>(k)] = data_.axis[i];
      p_[static_cast<std::size_t>(k)] = data_.p_axis[i];
    }
    X0_ = data_.X_BaseTip();
    const std::array<Vec3<S>, 3> hp{p_[0], p_[1], p_[2]}, hw{w_[0], w_[1], w_[2]};
    const std::array<Vec3<S>, 2> ap{p_[4], p_[5]}, aw{w_[4], w_[5]};
    hip_ = detail::nearest_point(hp, hw, fit_.hip_axes_miss);
    ankle_ = detail::nearest_point(ap, aw, fit_.ankle_axes_miss);
    scale_ = (hip_ - ankle_).norm() + (X0_.p - ankle_).norm() + S(1e-3);
    const S min_sin = S(1e-3);  // axes closer to parallel than 0.06° cannot be told apart
    const bool finite = detail::all_finite(model_.q_lower) && detail::all_finite(model_.q_upper) &&
                        detail::all_finite(X0_.R) && detail::all_finite(X0_.p) && detail::all_finite(hip_) &&
                        detail::all_finite(ankle_);
    const bool axes = w_[0].cross(w_[1]).norm() > min_sin && w_[1].cross(w_[2]).norm() > min_sin &&
                      w_[4].cross(w_[5]).norm() > min_sin;
    const Vec3<S> kh = hip_ - p_[3], ka = ankle_ - p_[3];
    const bool knee = (kh - w_[3] * w_[3].dot(kh)).norm() > min_sin * scale_ &&
                      (ka - w_[3] * w_[3].dot(ka)).norm() > min_sin * scale_;
    bool ordered = true;
    for (int k = 0; k < 6; ++k) ordered = ordered && model_.q_lower(k) <= model_.q_upper(k);
    fit_.valid = finite && axes && knee && ordered;
    // Rounding level: the misses stay below 1e3 ulp of the leg's size.
    const S rounding = S(1000) * std::numeric_limits<S>::epsilon() * scale_;
    fit_.exact = fit_.valid && fit_.hip_axes_miss <= rounding && fit_.ankle_axes_miss <= rounding;
    tolerance = detail::leg_ik_tolerance<S>();
    lm_options_.tolerance_position = lm_options_.tolerance_rotation = tolerance;
    lm_options_.restarts = 0;
    lm_options_.max_iterations = 100;  // assumed: LM from a closed-form seed converges in 10-40 when it can
  }

  /// X_BaseSole: the target tip pose in the chain's base frame. Never NaN out;
  /// ok only if the chain's FK of q meets the target within `tolerance`.
  Result solve(const Pose<Scalar_>& X_BaseSole, LegIkMode mode = LegIkMode::exact) noexcept {
    using S = Scalar_;
    Result res;
    res.q = safe_;
    res.clamped = mode == LegIkMode::nearest;
    if (!fit_.valid) return res;  // invalid_input: the configuration, not the call
    if (!detail::all_finite(X_BaseSole.R) || !detail::all_finite(X_BaseSole.p)) return res;
    if (!detail::is_rotation_matrix(X_BaseSole.R, detail::rotation_slack<S>())) {
      res.status = LegIkStatus::not_a_rotation;
      return res;
    }
    // Far beyond any reach: refuse before the arithmetic can overflow.
    if (!((X_BaseSole.p - X0_.p).norm() <= S(1e6) * scale_)) {
      res.status = LegIkStatus::too_far;
      return nearest_or_safe(res, mode, Configuration(safe_));
    }
    std::array<Configuration, 8> cand;
    std::array<bool, 8> have{};
    LegIkStatus reach = LegIkStatus::ok;
    const bool exact = fit_.exact;
    if (exact) {
      // The closed form is the answer: branches in greedy order, the first one
      // inside the limits that the chain's FK confirms (rounding: ≤ 2 steps).
      int outside = 0, first_limit = -1, found = 0;
      Configuration first{};
      branches(X_BaseSole, reach, false, -1, true, [&](int, const Configuration& qc) {
        if (found++ == 0) first = qc;
        Configuration q = qc;
        bool inside = true;
        for (int k = 0; k < 6 && inside; ++k) {
          inside = detail::snap_into(q(k), model_.q_lower(k), model_.q_upper(k), detail::limit_slack<S>());
          if (!inside && first_limit < 0) first_limit = k;
        }
        if (!inside) {
          ++outside;
          return false;
        }
        if (!check(X_BaseSole, q, res)) {
          const RefineResult<S> fit = newton_refine(model_, data_, X_BaseSole, q, 2, tolerance, tolerance);
          res.newton_steps += fit.steps;
          bool still = fit.converged;
          for (int k = 0; k < 6 && still; ++k)
            still = detail::snap_into(q(k), model_.q_lower(k), model_.q_upper(k), detail::limit_slack<S>());
          if (!still || !check(X_BaseSole, q, res)) return false;
        }
        res.q = q;
        res.status = LegIkStatus::ok;
        res.clamped = false;
        return true;
      });
      if (res.ok()) return res;
      if (outside > 0) {
        res.status = LegIkStatus::joint_limit;
        res.joint = first_limit;
      } else {
        res.status = reach == LegIkStatus::ok ? LegIkStatus::too_far : reach;
      }
      Configuration nearest = safe_;
      if (mode == LegIkMode::nearest) {
        if (found > 0 && res.status == LegIkStatus::joint_limit) {
          nearest = first;
        } else {
          candidates(X_BaseSole, cand, have, reach, true, -1);
          const int f = first_slot(have);
          if (f >= 0) nearest = cand[static_cast<std::size_t>(f)];
        }
      }
      return nearest_or_safe(res, mode, nearest);
    }
    // Not exact: the branches in greedy order, each re-solved for a corrected
    // target, then Newton steps on the exact chain; the first inside the limits
    // that the chain's FK confirms is the answer. Visited branches are kept as
    // the LM fallback's seeds.
    have.fill(false);
    int first_limit = -1;
    const int outside = 0;
    bool done = false;
    branches(X_BaseSole, reach, true, -1, true, [&](int slot, const Configuration& qc) {
      cand[static_cast<std::size_t>(slot)] = qc;
      have[static_cast<std::size_t>(slot)] = true;
      Configuration q = qc;
      if (!correct_target(X_BaseSole, slot, q, res.newton_steps)) return false;
      const RefineResult<S> fit = newton_refine(model_, data_, X_BaseSole, q, max_newton_steps, tolerance, tolerance);
      res.newton_steps += fit.steps;
      if (!fit.converged) return false;
      bool inside = true;
      for (int k = 0; k < 6 && inside; ++k) {
        q(k) = wrap_into(q(k), k);
        inside = detail::snap_into(q(k), model_.q_lower(k), model_.q_upper(k), detail::limit_slack<S>());
        if (!inside && first_limit < 0) first_limit = k;
      }
      // The check that makes ok mean ok: the chain's FK of the q returned.
      if (!inside || !check(X_BaseSole, q, res)) return false;
      res.q = q;
      res.status = LegIkStatus::ok;
      res.clamped = false;
      done = true;
      return true;
    });
    if (done) return res;
    // The LM fallback's seeds: the branches nearest to the reference first.
    std::array<int, 8> order{};
    std::array<S, 8> dist{};
    int m = 0;
    for (int c = 0; c < 8; ++c) {
      if (!have[static_cast<std::size_t>(c)]) continue;
      const S d = (cand[static_cast<std::size_t>(c)] - reference_).squaredNorm();
      int at = m++;
      while (at > 0 && dist[static_cast<std::size_t>(at - 1)] > d) {
        order[static_cast<std::size_t>(at)] = order[static_cast<std::size_t>(at - 1)];
        dist[static_cast<std::size_t>(at)] = dist[static_cast<std::size_t>(at - 1)];
        --at;
      }
      order[static_cast<std::size_t>(at)] = c;
      dist[static_cast<std::size_t>(at)] = d;
    }
    // Non-exact chains near the reach boundary (a straight knee) or a limit:
    // the ideal chain's reach differs from the real one's, so the last resort
    // is the exact chain's LM (solve_ik, limits by projection) from the
    // branches nearest to the reference.
    for (int o = 0; o < m && o < lm_branches; ++o) {
      PoseTask<S> task;
      task.X_target = X_BaseSole;
      const IkResult<S, 6> lm =
          solve_ik(model_, data_, cand[static_cast<std::size_t>(order[static_cast<std::size_t>(o)])], lm_options_, task);
      res.newton_steps += lm.iterations;
      if (lm.ok() && model_.within_limits(lm.q) && check(X_BaseSole, lm.q, res)) {
        res.q = lm.q;
        res.status = LegIkStatus::ok;
        res.clamped = false;
        return res;
      }
    }
    if (lm_restarts > 0) {  // spread seeds (solve_ik's restarts) as the very last resort
      PoseTask<S> task;
      task.X_target = X_BaseSole;
      IkOptions<S> o = lm_options_;
      o.restarts = lm_restarts;
      const IkResult<S, 6> lm = solve_ik(model_, data_, reference_, o, task);
      res.newton_steps += lm.iterations;
      if (lm.ok() && model_.within_limits(lm.q) && check(X_BaseSole, lm.q, res)) {
        res.q = lm.q;
        res.status = LegIkStatus::ok;
        res.clamped = false;
        return res;
      }
    }
    if (outside > 0 || first_limit >= 0) {
      res.status = LegIkStatus::joint_limit;
      res.joint = first_limit >= 0 ? first_limit : first_outside(cand[static_cast<std::size_t>(first_slot(have))]);
    } else {
      res.status = reach == LegIkStatus::ok ? LegIkStatus::too_far : reach;  // nothing converged: at the boundary
    }
    Configuration nearest = safe_;
    if (mode == LegIkMode::nearest) {
      candidates(X_BaseSole, cand, have, reach, true, -1);
      const int f = first_slot(have);
      if (f >= 0) nearest = model_.clamp(cand[static_cast<std::size_t>(f)]);
    }
    return nearest_or_safe(res, mode, nearest);
  }

  const LegIkFit<Scalar_>& fit() const noexcept { return fit_; }
  const Model<Chain_, Scalar_>& model() const noexcept { return model_; }
  const Configuration& reference() const noexcept { return reference_; }
  void set_reference(const Configuration& q) noexcept { reference_ = model_.clamp(q); }
  /// The ideal hip point (the hip axes' crossing) and ankle point at q = 0, base frame.
  const Vec3<Scalar_>& hip_point() const noexcept { return hip_; }
  const Vec3<Scalar_>& ankle_point() const noexcept { return ankle_; }

  /// Bound of the Newton steps per branch on a non-exact chain (each one FK and
  /// Jacobian, ~0.2 µs); assumed: 3 cm hip offsets need 3-5.
  int max_newton_steps = 8;
  /// Bound of the target corrections per branch on a non-exact chain (each one
  /// closed form and FK); assumed: the error shrinks ~10× a pass at 3 cm offsets.
  int max_target_corrections = 8;
  /// Branches the LM fallback starts from (each at most 40 FK evaluations,
  /// ~8 µs); assumed: all 8 are needed for 99.99 % at 4 cm hip offsets.
  int lm_branches = 8;
  /// Spread-seed restarts of a last LM from the reference (0: none); assumed:
  /// 8 lift the random 4 cm families from 99.9 % to 99.99 % (tests/test_leg_ik.cpp).
  int lm_restarts = 8;
  /// m and rad: the answer's FK error bound (detail::leg_ik_tolerance).
  Scalar_ tolerance{};

 private:
  using S = Scalar_;

  /// A joint angle moved by whole turns towards its limits' middle if outside.
  S wrap_into(const S& x, int k) const noexcept {
    if (x >= model_.q_lower(k) && x <= model_.q_upper(k)) return x;
    return detail::wrap_near(x, S(0.5) * (model_.q_lower(k) + model_.q_upper(k)));
  }

  static int first_slot(const std::array<bool, 8>& have) noexcept {
    for (int c = 0; c < 8; ++c)
      if (have[static_cast<std::size_t>(c)]) return c;
    return -1;
  }

  /// Non-exact chains: the closed form of branch `slot` re-solved for a target
  /// moved by the real chain's error (fixed point X' <- (X·X_real(q)⁻¹)·X'),
  /// until q is within Newton's reach of the real solution. Each pass: one
  /// closed form and one FK; the error shrinks by about offset / leg length.
  bool correct_target(const Pose<S>& X, int slot, Configuration& q, int& passes) noexcept {
    Pose<S> Xp = X;
    std::array<Configuration, 8> cand;
    std::array<bool, 8> have{};
    LegIkStatus reach = LegIkStatus::ok;
    const S near = S(1e-3) * scale_;
    for (int it = 0; it < max_target_corrections; ++it) {
      const Pose<S>& Xr = forward_kinematics(model_, data_, q);
      const Mat3<S> E = X.R * Xr.R.transpose();
      const Vec3<S> ep = X.p - Xr.p;
      const Vec3<S> er(E(2, 1) - E(1, 2), E(0, 2) - E(2, 0), E(1, 0) - E(0, 1));
      if (ep.norm() <= near && S(0.5) * er.norm() <= S(1e-3) && E.trace() > S(1)) return true;
      // X' <- X'·Xr⁻¹·X: the ideal-to-real discrepancy Xr·X'⁻¹ taken as fixed.
      const Mat3<S> D = Xp.R * Xr.R.transpose();
      Xp.p = D * (X.p - Xr.p) + Xp.p;
      Xp.R = D * X.R;
      candidates(Xp, cand, have, reach, true, slot);
      ++passes;
      if (!have[static_cast<std::size_t>(slot)]) return false;
      q = cand[static_cast<std::size_t>(slot)];
    }
    return true;  // let Newton try from the last pass
  }

  int first_outside(const Configuration& q) const noexcept {
    for (int k = 0; k < 6; ++k)
      if (!(q(k) >= model_.q_lower(k) - detail::limit_slack<S>() && q(k) <= model_.q_upper(k) + detail::limit_slack<S>()))
        return k;
    return -1;
  }

  bool check(const Pose<S>& X_target, const Configuration& q, Result& res) noexcept {
    const Pose<S>& X = forward_kinematics(model_, data_, q);
    const Mat3<S> M = X_target.R * X.R.transpose();
    const Vec3<S> e(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
    res.position_error = (X_target.p - X.p).norm();
    res.rotation_error = S(0.5) * e.norm();
    return res.position_error <= tolerance && res.rotation_error <= tolerance && M.trace() > S(1);
  }

  Result& nearest_or_safe(Result& res, LegIkMode mode, const Configuration& nearest) const noexcept {
    if (mode == LegIkMode::nearest && detail::all_finite(nearest)) {
      res.q = model_.clamp(nearest);
      res.clamped = true;
    } else {
      res.q = safe_;
      res.clamped = mode == LegIkMode::nearest;
    }
    return res;
  }

  /// The ideal chain's branches for the target: slot kb·4 + ab·2 + hb (knee,
  /// ankle, hip sign), have[slot] where it exists; angles wrapped towards the
  /// limits. to_shell: a target out of the ideal reach is moved onto it instead
  /// of refused (nearest mode, non-exact chains). only >= 0: that slot alone.
  void candidates(const Pose<S>& X, std::array<Configuration, 8>& out, std::array<bool, 8>& have, LegIkStatus& reach,
                  bool to_shell, int only) const noexcept {
    have.fill(false);
    branches(X, reach, to_shell, only, false, [&](int slot, const Configuration& q) {
      out[static_cast<std::size_t>(slot)] = q;
      have[static_cast<std::size_t>(slot)] = true;
      return false;
    });
  }

  /// The branches as above, each passed to visit(slot, q) until it returns
  /// true. greedy: knee, then ankle, then hip branch, each level nearest to the
  /// reference first (the first visit costs ~10 atan2 instead of ~33).
  template <class Visit>
  void branches(const Pose<S>& X, LegIkStatus& reach, bool to_shell, int only, bool greedy, Visit&& visit) const noexcept {
    using std::acos;
    // g = X·X0⁻¹ = e1·…·e6 (product of exponentials at q = 0).
    const Mat3<S> gR = X.R * X0_.R.transpose();
    const Vec3<S> gp = X.p - gR * X0_.p;
    const Vec3<S> gA = gR * ankle_ + gp;
    // Knee (subproblem 3): |Rot4·(A − p4) + p4 − H| = |gA − H|.
    const Vec3<S>& w4 = w_[3];
    const S delta2 = (gA - hip_).squaredNorm();
    const Vec3<S> u = ankle_ - p_[3], v = hip_ - p_[3];
    const Vec3<S> un = u - w4 * w4.dot(u), vn = v - w4 * w4.dot(v);
    const S along = w4.dot(u) - w4.dot(v);
    const S dn2 = delta2 - along * along;
    const S nu = un.norm(), nv = vn.norm();
    const detail::Turn<S> theta0 = detail::pk_rotate_onto(w4, u, v);
    S cphi = (nu * nu + nv * nv - dn2) / (S(2) * nu * nv);
    const S shell_slack = S(64) * std::numeric_limits<S>::epsilon();
    if (!detail::is_finite(cphi)) return;
    if (cphi > S(1)) {
      if (cphi > S(1) + shell_slack && !to_shell) {
        reach = LegIkStatus::too_near;
        return;
      }
      cphi = S(1);
    } else if (cphi < S(-1)) {
      if (cphi < S(-1) - shell_slack && !to_shell) {
        reach = LegIkStatus::too_far;
        return;
      }
      cphi = S(-1);
    }
    using std::sqrt;
    const S phi = acos(cphi), sphi = sqrt(std::max(S(0), (S(1) - cphi) * (S(1) + cphi)));
    const Vec3<S> gH = gR.transpose() * (hip_ - gp);  // g⁻¹·H
    const S ankle_slack = (to_shell ? S(1) : S(1e3) * std::numeric_limits<S>::epsilon()) * scale_ * scale_;
    const Vec3<S> x3 = w_[2].unitOrthogonal();  // a vector normal to w3 for the last hip angle
    // Distance of joint k's candidate angle to the reference, an angle outside
    // the limits counting as far (so the greedy order tries the feasible first).
    const auto dk = [&](const S& x, int k) {
      const S w = wrap_into(x, k), d = w - reference_(k);
      return d * d + (w < model_.q_lower(k) || w > model_.q_upper(k) ? S(100) : S(0));
    };
    const auto first_knee = [&] {
      if (!greedy) return 0;
      const S d0 = dk(detail::wrap_near(theta0.angle + phi, S(0)), 3);
      const S d1 = dk(detail::wrap_near(theta0.angle - phi, S(0)), 3);
      return d1 < d0 ? 1 : 0;
    }();
    for (int kn = 0; kn < 2; ++kn) {
      const int kb = kn == 0 ? first_knee : 1 - first_knee;
      if (only >= 0 && only / 4 != kb) continue;
      // q4 = θ0 ± φ, its cosine and sine by the angle sums.
      const S sg = kb == 0 ? S(1) : S(-1);
      const S q4 = detail::wrap_near(theta0.angle + sg * phi, S(0));
      const Mat3<S> R4 = detail::axis_rotation(w4, theta0.c * cphi - sg * theta0.s * sphi,
                                               theta0.s * cphi + sg * theta0.c * sphi);
      const Vec3<S> p4H = R4.transpose() * (hip_ - p_[3]) + p_[3];  // e4⁻¹·H
      // Ankle (subproblem 2): Rot5·Rot6·(g⁻¹H − A) = e4⁻¹H − A.
      std::array<detail::Turn<S>, 2> t5{}, t6{};
      if (!detail::pk_two_rotations(w_[4], w_[5], Vec3<S>(gH - ankle_), Vec3<S>(p4H - ankle_), ankle_slack, t5, t6))
        continue;
      const int first_ankle =
          greedy && dk(t5[1].angle, 4) + dk(t6[1].angle, 5) < dk(t5[0].angle, 4) + dk(t6[0].angle, 5)
              ? 1 : 0;
      for (int an = 0; an < 2; ++an) {
        const int ab = an == 0 ? first_ankle : 1 - first_ankle;
        if (only >= 0 && (only / 2) % 2 != ab) continue;
        const detail::Turn<S>& a5 = t5[static_cast<std::size_t>(ab)];
        const detail::Turn<S>& a6 = t6[static_cast<std::size_t>(ab)];
        const Mat3<S> R5 = detail::axis_rotation(w_[4], a5.c, a5.s);
        const Mat3<S> R6 = detail::axis_rotation(w_[5], a6.c, a6.s);
        // Hip: Rot1·Rot2·Rot3 = gR·Rot6ᵀ·Rot5ᵀ·Rot4ᵀ.
        const Mat3<S> RM = gR * R6.transpose() * R5.transpose() * R4.transpose();
        std::array<detail::Turn<S>, 2> t1{}, t2{};
        if (!detail::pk_two_rotations(w_[0], w_[1], w_[2], Vec3<S>(RM * w_[2]), S(1e-6), t1, t2)) continue;
        const int first_hip =
            greedy && dk(t1[1].angle, 0) + dk(t2[1].angle, 1) < dk(t1[0].angle, 0) + dk(t2[0].angle, 1)
                ? 1 : 0;
        for (int hn = 0; hn < 2; ++hn) {
          const int hb = hn == 0 ? first_hip : 1 - first_hip;
          const int slot = kb * 4 + ab * 2 + hb;
          if (only >= 0 && only != slot) continue;
          const detail::Turn<S>& a1 = t1[static_cast<std::size_t>(hb)];
          const detail::Turn<S>& a2 = t2[static_cast<std::size_t>(hb)];
          const Mat3<S> R12 = detail::axis_rotation(w_[0], a1.c, a1.s) * detail::axis_rotation(w_[1], a2.c, a2.s);
          const S t3 = detail::pk_rotate_onto(w_[2], x3, Vec3<S>(R12.transpose() * RM * x3)).angle;
          Configuration q;
          q << a1.angle, a2.angle, t3, q4, a5.angle, a6.angle;
          for (int k = 0; k < 6; ++k) q(k) = wrap_into(q(k), k);
          if (!detail::all_finite(q)) continue;
          if (visit(slot, q)) return;
        }
      }
    }
  }

  Model<Chain_, Scalar_> model_;
  Data<Chain_, Scalar_> data_{};
  LegIkFit<Scalar_> fit_{};
  std::array<Vec3<Scalar_>, 6> w_{}, p_{};  ///< joint axes and points on them at q = 0
  Pose<Scalar_> X0_{};                       ///< the tip at q = 0
  Vec3<Scalar_> hip_ = Vec3<Scalar_>::Zero(), ankle_ = Vec3<Scalar_>::Zero();
  Scalar_ scale_{1};
  IkOptions<Scalar_> lm_options_{};
  Configuration safe_ = Configuration::Zero(), reference_ = Configuration::Zero();
};

/// The FUmanoid parallelogram leg (thesis §5.1): fumanoid::LegIk with the
/// dimensions and limits read from the chain's geometry; answers checked on the
/// chain's FK; where the geometry departs from the §5.1 parametrisation
/// (fit().exact false), the closed form seeds solve_ik with HIP_PITCH locked.
/// Holds an FK workspace: one instance per thread.
template <class Scalar_> class LegIk<fumanoid::LegChain, Scalar_, LegIkFamily::fumanoid> {
 public:
  using Chain = fumanoid::LegChain;
  using Scalar = Scalar_;
  using Configuration = Vec<Scalar_, fumanoid::LEG_DOF>;
  using Result = LegIkSolution<Scalar_, fumanoid::LEG_DOF>;

  template <class G>
  explicit LegIk(const ChainGeometry<Chain, G>& g) : model_(g), closed_(make_closed(g, side_, fit_)) {
    safe_ = model_.clamp(Configuration::Zero());
    tolerance = detail::leg_ik_tolerance<Scalar_>();
    options_.tolerance_position = options_.tolerance_rotation = tolerance;
    options_.restarts = 0;
    options_.max_iterations = 60;
  }

  /// The sole at p_TorsoSole (chain base frame) with orientation Rz(yaw), HIP_PITCH at o.hip_pitch.
  Result solve(const Vec3<Scalar_>& p_TorsoSole, const Scalar_& yaw, const fumanoid::LegIkOptions<Scalar_>& o = {}) noexcept {
    Pose<Scalar_> X;
    X.p = p_TorsoSole;
    X.R = rot_z(detail::is_finite(yaw) ? yaw : Scalar_(0));
    return solve_impl(X, yaw, o, detail::is_finite(yaw));
  }

  /// Any sole pose (chain base frame): the closed form solves its position and
  /// yaw; a tilted sole is reached by the locked-hip-pitch LM from that seed.
  Result solve(const Pose<Scalar_>& X_TorsoSole, LegIkMode mode = LegIkMode::exact) noexcept {
    using std::atan2;
    fumanoid::LegIkOptions<Scalar_> o;
    o.mode = mode;
    if (!detail::all_finite(X_TorsoSole.R) || !detail::all_finite(X_TorsoSole.p)) return solve_impl(X_TorsoSole, Scalar_(0), o, false);
    const Scalar_ yaw = atan2(X_TorsoSole.R(1, 0), X_TorsoSole.R(0, 0));
    return solve_impl(X_TorsoSole, yaw, o, true);
  }

  const LegIkFit<Scalar_>& fit() const noexcept { return fit_; }
  const Model<Chain, Scalar_>& model() const noexcept { return model_; }
  const fumanoid::LegIk<Scalar_>& closed_form() const noexcept { return closed_; }
  Scalar_ tolerance{};

 private:
  using S = Scalar_;

  template <class G>
  static fumanoid::LegIk<S> make_closed(const ChainGeometry<Chain, G>& g, Side& side, LegIkFit<S>& fit) {
    const auto v = [](const G& x) { return S(static_cast<double>(detail::value_of(x))); };
    side = v(g.joints[0].origin.y) >= S(0) ? Side::left : Side::right;
    fumanoid::LegDimensions<S> d;
    d.hip_offset_y = side == Side::left ? v(g.joints[0].origin.y) : -v(g.joints[0].origin.y);
    d.hip_yaw_to_roll = -v(g.joints[1].origin.z);
    d.thigh = -v(g.joints[3].bar[2]);
    d.knee = -v(g.joints[4].origin.z);
    d.shank = -v(g.joints[5].bar[2]);
    d.ankle_to_sole = -v(g.joints[8].origin.z);
    const auto lim = [&](std::size_t i, bool mirrors) {
      Limits<S> l{v(g.joints[i].limits.lower), v(g.joints[i].limits.upper)};
      return side == Side::right && mirrors ? l.negated() : l;
    };
    fumanoid::LegLimits<S> l;
    l.hip_yaw = lim(0, true);
    l.hip_roll = lim(1, true);
    l.hip_pitch = lim(2, false);
    l.knee_top = lim(3, false);
    l.knee_bottom = lim(5, false);
    l.foot_pitch = lim(6, false);
    l.foot_roll = lim(7, true);
    // The departure: every placement and bar against the §5.1 leg of these dimensions.
    const Model<Chain, S> real(g), ideal(fumanoid::leg_geometry<S>(side, d, fumanoid::LegMasses<S>{}, l));
    S miss(0);
    for (std::size_t i = 0; i < Chain::n_joints; ++i) {
      const S m = std::max({(real.joints[i].R0 - ideal.joints[i].R0).cwiseAbs().maxCoeff(),
                            (real.joints[i].p0 - ideal.joints[i].p0).cwiseAbs().maxCoeff(),
                            (real.joints[i].bar - ideal.joints[i].bar).cwiseAbs().maxCoeff()});
      miss = m > miss || !detail::is_finite(m) ? m : miss;
    }
    fit.family = LegIkFamily::fumanoid;
    fit.offsets_miss = miss;
    bool ordered = true;
    for (int k = 0; k < fumanoid::LEG_DOF; ++k) ordered = ordered && real.q_lower(k) <= real.q_upper(k);
    fit.valid = detail::is_finite(miss) && ordered && d.thigh > S(0) && d.shank > S(0) &&
                detail::all_finite(real.q_lower) && detail::all_finite(real.q_upper);
    fit.exact = fit.valid && miss <= S(1000) * std::numeric_limits<S>::epsilon();
    return fumanoid::LegIk<S>(side, d, l);
  }

  bool check(const Pose<S>& X_target, const Configuration& q, Result& res) noexcept {
    const Pose<S>& X = forward_kinematics(model_, data_, q);
    const Mat3<S> M = X_target.R * X.R.transpose();
    const Vec3<S> e(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
    res.position_error = (X_target.p - X.p).norm();
    res.rotation_error = S(0.5) * e.norm();
    return res.position_error <= tolerance && res.rotation_error <= tolerance && M.trace() > S(1);
  }

  Result solve_impl(const Pose<S>& X, const S& yaw, const fumanoid::LegIkOptions<S>& o, bool finite) noexcept {
    Result res;
    res.q = safe_;
    res.clamped = o.mode == LegIkMode::nearest;
    if (!fit_.valid || !finite || !detail::all_finite(X.p) || !detail::is_finite(o.hip_pitch)) return res;
    if (!detail::is_rotation_matrix(X.R, detail::rotation_slack<S>())) {
      res.status = LegIkStatus::not_a_rotation;
      return res;
    }
    fumanoid::LegIkOptions<S> oe = o;
    oe.mode = LegIkMode::nearest;  // a seed for the LM below even when the closed form fails
    auto cf = closed_.solve_torso(X.p, yaw, oe);
    if (cf.status == LegIkStatus::joint_limit) {  // the other knee branch may lie inside the limits
      oe.knee_forward = !oe.knee_forward;
      const auto other = closed_.solve_torso(X.p, yaw, oe);
      if (other.ok()) cf = other;
    }
    static_cast<LegIkResult<S, fumanoid::LEG_DOF>&>(res) = cf;
    res.clamped = false;
    if (cf.ok() && check(X, cf.q, res)) return res;
    // A level sole on the §5.1 leg: the closed form's refusal is the answer.
    const bool level = (X.R - rot_z(yaw)).cwiseAbs().maxCoeff() <= detail::rotation_slack<S>();
    if (cf.ok() || !fit_.exact || !level || cf.status == LegIkStatus::joint_limit) {
      // Tilted sole, a chain off §5.1, or a closed-form answer the chain does
      // not confirm: the exact chain's LM from the closed form, hip pitch held.
      PoseTask<S> task;
      task.X_target = X;
      Configuration seed = detail::all_finite(cf.q) ? cf.q : safe_;
      seed(fumanoid::HIP_PITCH) = detail::clamp(o.hip_pitch, model_.q_lower(fumanoid::HIP_PITCH), model_.q_upper(fumanoid::HIP_PITCH));
      options_.locked = 1ull << fumanoid::HIP_PITCH;
      const IkResult<S, fumanoid::LEG_DOF> lm = solve_ik(model_, data_, seed, options_, task);
      res.newton_steps = lm.iterations;
      if (lm.ok() && model_.within_limits(lm.q) && check(X, lm.q, res)) {
        res.q = lm.q;
        res.status = LegIkStatus::ok;
        res.joint = -1;
        return res;
      }
      if (cf.ok()) res.status = LegIkStatus::too_far;  // the closed form's answer did not hold on the chain
    }
    res.q = o.mode == LegIkMode::nearest && detail::all_finite(cf.q) ? model_.clamp(cf.q) : safe_;
    res.clamped = o.mode == LegIkMode::nearest;
    return res;
  }

  Side side_ = Side::left;
  LegIkFit<Scalar_> fit_{};
  Model<Chain, Scalar_> model_;
  fumanoid::LegIk<Scalar_> closed_;
  Data<Chain, Scalar_> data_{};
  IkOptions<Scalar_> options_{};
  Configuration safe_ = Configuration::Zero();
};

}  // namespace legkit
