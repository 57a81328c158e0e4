// LegIk for the six-revolute family (the file comment of leg_ik.hpp): hip
// Z-X-Y, Y-X-Z or X-Y-Z, knee Y, ankle Y-X or X-Y, solved in product-of-
// exponentials form with the Paden-Kahan subproblems; bounded Newton steps on
// the exact chain where its axes do not meet as the family assumes.
#pragma once

#include "legkit/chain/numeric_ik.hpp"
#include "legkit/core/ranked.hpp"
#include "legkit/ik/leg_ik_family.hpp"
#include "legkit/ik/newton_refine.hpp"
#include "legkit/ik/paden_kahan.hpp"

#include <array>

namespace legkit {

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
    return solve_from(X_BaseSole, mode, nullptr);
  }

  /// Warm start, for a target near one solved before (the last frame's):
  /// Newton steps on the exact chain from q_warm first, at most
  /// `warm_newton_steps` of at most 0.2 rad per joint each, so the answer stays
  /// on q_warm's branch (r.warm); ok, as ever, only inside the limits and where
  /// the chain's FK meets the target. Where they do not converge (a far or
  /// unreachable target, a non-finite q_warm), and on an exact chain, whose
  /// closed form costs less, the cold solve above, which also refuses bad
  /// targets; its Newton steps count the warm ones too.
  Result solve(const Pose<Scalar_>& X_BaseSole, LegIkMode mode, const Configuration& q_warm) noexcept {
    return solve_from(X_BaseSole, mode, &q_warm);
  }

  const LegIkFit<Scalar_>& fit() const noexcept { return fit_; }
  const Model<Chain_, Scalar_>& model() const noexcept { return model_; }
  const Configuration& reference() const noexcept { return reference_; }
  void set_reference(const Configuration& q) noexcept { reference_ = model_.clamp(q); }
  /// The ideal hip point (the hip axes' crossing) and ankle point at q = 0, base frame.
  const Vec3<Scalar_>& hip_point() const noexcept { return hip_; }
  const Vec3<Scalar_>& ankle_point() const noexcept { return ankle_; }

  /// Bound of the Newton steps of a warm start (solve with q_warm) before the
  /// cold solve. Measured (bench LegIk/*/generated_warm, seeds 0.05 rad off in
  /// every joint, 64 targets uniform in the limits' middle 80 %): with 6 the
  /// warm steps answer 97 % on the G1 and the OP3 (4: 84-88 %, at more cost;
  /// 8: no more); targets 0.02 rad from the seed near a walking stance take
  /// 3.2 (double) and 2.0 (float) per target (test_leg_ik).
  int warm_newton_steps = 6;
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
  /// 8 lift the random 4 cm families from 99.9 % to 99.99 %, 64 the G1 (hips
  /// near gimbal lock, joints near their wide limits) from 99.97 % to 99.99 %
  /// and the OP3 from 99.990 % to 99.997 % (10^5 round trips a leg). Only
  /// targets every branch missed get here (about 1 in 10^4); each restart is
  /// at most 100 FK + Jacobian evaluations (~20 µs on a PC), so such a call
  /// can take 1-2 ms: for a hard per-frame budget set it lower.
  int lm_restarts = 64;
  /// m and rad: the answer's FK error bound (detail::leg_ik_tolerance).
  Scalar_ tolerance{};

 private:
  using S = Scalar_;

  /// solve() and its warm start (q_warm: null for the cold solve).
  Result solve_from(const Pose<S>& X_BaseSole, LegIkMode mode, const Configuration* q_warm) noexcept {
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
    // Warm start: Newton steps from the seed first, the closed form where they miss.
    if (q_warm != nullptr && !fit_.exact && warm_newton_steps > 0 && detail::all_finite(*q_warm)) {
      Configuration q = *q_warm;
      const RefineResult<S> fit = refine(X_BaseSole, q, warm_newton_steps);
      res.newton_steps = fit.steps;
      bool inside = fit.converged;
      for (int k = 0; k < 6 && inside; ++k)
        inside = detail::snap_into(q(k), model_.q_lower(k), model_.q_upper(k), detail::limit_slack<S>());
      if (inside && check(X_BaseSole, q, res)) {
        res.q = q;
        res.status = LegIkStatus::ok;
        res.clamped = false;
        res.warm = true;
        return res;
      }
      res.position_error = res.rotation_error = S(0);  // the cold solve's own, if it checks any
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
          const RefineResult<S> fit = refine(X_BaseSole, q, 2);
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
      const RefineResult<S> fit = refine(X_BaseSole, q, max_newton_steps);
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
      detail::insert_ranked(order, dist, m, c, S((cand[static_cast<std::size_t>(c)] - reference_).squaredNorm()));
    }
    // Non-exact chains near the reach boundary (a straight knee) or a limit:
    // the ideal chain's reach differs from the real one's, so the last resort
    // is the exact chain's LM (solve_ik, limits by projection) from the
    // branches nearest to the reference.
    const auto lm_meets = [&](const Configuration& seed, const IkOptions<S>& o) noexcept {
      PoseTask<S> task;
      task.X_target = X_BaseSole;
      const IkResult<S, 6> lm = solve_ik(model_, data_, seed, o, task);
      fk_current_ = false;  // solve_ik's last FK need not be of lm.q
      res.newton_steps += lm.iterations;
      if (!(lm.ok() && model_.within_limits(lm.q) && check(X_BaseSole, lm.q, res))) return false;
      res.q = lm.q;
      res.status = LegIkStatus::ok;
      res.clamped = false;
      return true;
    };
    for (int o = 0; o < m && o < lm_branches; ++o)
      if (lm_meets(cand[static_cast<std::size_t>(order[static_cast<std::size_t>(o)])], lm_options_)) return res;
    if (lm_restarts > 0) {  // spread seeds (solve_ik's restarts) as the very last resort
      IkOptions<S> o = lm_options_;
      o.restarts = lm_restarts;
      if (lm_meets(reference_, o)) return res;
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
      const Pose<S>& Xr = fk(q);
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
    return detail::meets_target(X_target, fk(q), tolerance, res);
  }

  /// The chain's FK of q in data_, computed only if data_ does not hold it
  /// already: the target corrections, the Newton steps and the final check
  /// often ask for the same q in turn.
  const Pose<S>& fk(const Configuration& q) noexcept {
    if (!holds_fk(q)) forward_kinematics(model_, data_, q);
    held(q);
    return data_.X_BaseTip();
  }
  /// Whether data_ holds the FK of q; held(q): it now does.
  bool holds_fk(const Configuration& q) const noexcept { return fk_current_ && q == q_fk_; }
  void held(const Configuration& q) noexcept {
    q_fk_ = q;
    fk_current_ = true;
  }

  /// Newton steps on the exact chain from q (newton_refine), data_ reused if current.
  RefineResult<S> refine(const Pose<S>& X_target, Configuration& q, int max_steps) noexcept {
    NewtonOptions<S> o;
    o.max_steps = max_steps;
    o.tolerance_position = o.tolerance_rotation = tolerance;
    o.data_current = holds_fk(q);
    const RefineResult<S> fit = newton_refine(model_, data_, X_target, q, o);
    held(q);  // newton_refine leaves the FK of the q it returns in data_
    return fit;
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
      // One slot asked for: only its ankle and hip branches (half the atan2s).
      if (!detail::pk_two_rotations(w_[4], w_[5], Vec3<S>(gH - ankle_), Vec3<S>(p4H - ankle_), ankle_slack, t5, t6,
                                    only >= 0 ? (only / 2) % 2 : -1))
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
        if (!detail::pk_two_rotations(w_[0], w_[1], w_[2], Vec3<S>(RM * w_[2]), S(1e-6), t1, t2,
                                      only >= 0 ? only % 2 : -1))
          continue;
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
  Configuration q_fk_ = Configuration::Zero();  ///< the q whose FK data_ holds, if fk_current_
  bool fk_current_ = false;
};

}  // namespace legkit
