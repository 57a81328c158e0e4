// Damped-least-squares numeric IK over stacked tasks (thesis §5.2, erratum:
// the error, not the target, is mapped, through a damped inverse). Levenberg-
// Marquardt steps with step acceptance, joint limits by projection with an
// active set, bounded iterations; failure is a value, the output always finite
// and inside the limits.
#pragma once

#include "legkit/chain/ik_tasks.hpp"
#include "legkit/core/ranked.hpp"
#include "legkit/core/small_linear.hpp"

#include <array>
#include <limits>
#include <type_traits>

namespace legkit {

enum class IkStatus {
  converged,       ///< every task within tolerance
  no_convergence,  ///< the iteration bound was reached while the error still fell
  singular,        ///< stuck, no joint at a limit: no step reduces the error (a singularity or a local minimum)
  invalid_input,   ///< NaN or infinite seed or target; the seed (clamped) is returned
  out_of_reach,    ///< provably unreachable: a tip target beyond the chain's reach (sum of its link lengths)
  joint_limit,     ///< stuck with joints held at their limits: the limits keep the tasks from their targets
};

constexpr const char* to_string(IkStatus s) noexcept {
  switch (s) {
    case IkStatus::converged: return "converged";
    case IkStatus::no_convergence: return "no convergence within the iteration budget";
    case IkStatus::singular: return "stuck: singular or a local minimum";
    case IkStatus::invalid_input: return "invalid input";
    case IkStatus::out_of_reach: return "target outside the reachable set";
    case IkStatus::joint_limit: return "held by joint limits";
  }
  return "?";
}

template <class Scalar_> struct IkOptions {
  /// Steps tried per descent (each one FK plus the tasks), accepted or not.
  /// Worst case of a call: (1 + restarts)·(max_iterations + 1) evaluations
  /// (a 7-DoF leg here: about 0.3 µs each). Assumed; warm seeds need 3-10.
  int max_iterations = 100;
  Scalar_ tolerance_position = Scalar_(1e-6);  ///< m
  Scalar_ tolerance_rotation = Scalar_(1e-6);  ///< rad
  Scalar_ damping = Scalar_(1e-4);             ///< initial LM damping λ (squared units of e)
  Scalar_ max_step = Scalar_(0.5);             ///< rad (or m) per joint per iteration
  /// Further attempts from deterministic spread seeds when the first one ends
  /// in a local minimum (e.g. against a joint limit); the best result wins.
  /// Measured from q = 0 (test_ik_cold_seed): with 16 the OP3's legs 100 %,
  /// 40 random legs 99.975 %, the G1's 99.57 % (91.9 % with 4). They
  /// cost only where the first descent fails, but there fully: a target held
  /// by the limits takes 71 -> 225 µs (OP3 leg) and 90 -> 272 µs (G1) on a
  /// PC (bench IkHeld/). For a hard per-frame budget from a warm seed, 0.
  int restarts = 16;
  /// Before the restarts, this many spread seeds (at most 64) are ranked by
  /// their task error (one FK each) and the restarts start from the best of
  /// them first; restarts beyond these take the further spread seeds in turn.
  /// 0: the spread seeds in turn. Measured from q = 0 with 4 restarts
  /// (test_ik_cold_seed): 20 random legs, 10^4 targets, 99.90 % -> 99.91 %;
  /// the G1's leg 90.5 % -> 91.9 %. 32 (assumed): about one descent's work,
  /// spent only when the first descent fails.
  int restart_candidates = 32;
  /// Share of each joint's range by which the caller's seed is first moved
  /// inside the limits (0: taken as it is). For a cold seed (no previous
  /// solution, e.g. q = 0): a knee seeded straight sits on a singularity, and
  /// often on its limit, where the first steps cannot tell which way it bends
  /// and the descent ends held by that limit; 0.2 starts it bent. Measured
  /// from q = 0 on 10^4 targets with 0 restarts (test_ik_cold_seed): the OP3's
  /// leg 81 % -> 99.7 %, random legs 78 % -> 96 %, the G1's 51 % -> 70 %.
  /// Keep 0 for warm seeds: moving them costs steps. Infinite limits: no move.
  Scalar_ seed_margin = Scalar_(0);
  /// Bit k set: DoF k stays at its seed value (e.g. the FUmanoid's HIP_PITCH
  /// and FOOT_PITCH, held constant by the walker, thesis §5.1).
  unsigned long long locked = 0;
};

/// Invariant: q is finite and inside the model's limits whatever the status.
template <class Scalar_, int Dof> struct IkResult {
  Vec<Scalar_, Dof> q = Vec<Scalar_, Dof>::Zero();
  IkStatus status = IkStatus::invalid_input;
  int iterations = 0;
  Scalar_ position_error{};  ///< worst task, m
  Scalar_ rotation_error{};  ///< worst task, rad
  bool ok() const noexcept { return status == IkStatus::converged; }
};

namespace detail {

template <class S> struct StackError {
  S cost{};
  S position{};
  S rotation{};
};

template <class M, class D, class E, class J, class... Tasks>
StackError<typename M::Scalar> evaluate_stack(const M& model, D& data, E& e, J& Jac,
                                              const Tasks&... tasks) noexcept {
  using S = typename M::Scalar;
  StackError<S> out;
  int row = 0;
  const auto one = [&](const auto& task) {
    using T = std::remove_cvref_t<decltype(task)>;
    Mat<S, T::rows, 1> e_t;
    Mat<S, T::rows, M::dof> J_t;
    const TaskError<S> err = task.evaluate(model, data, e_t, J_t);
    for (int r = 0; r < T::rows; ++r) {
      e(row + r) = e_t(r);
      for (int k = 0; k < M::dof; ++k) Jac(row + r, k) = J_t(r, k);
    }
    row += T::rows;
    out.position = out.position < err.position ? err.position : out.position;
    out.rotation = out.rotation < err.rotation ? err.rotation : out.rotation;
  };
  (one(tasks), ...);
  out.cost = e.squaredNorm();
  return out;
}

}  // namespace detail

namespace detail {

/// An upper bound of the tip's distance from the first joint's origin over
/// every configuration inside the limits: the sum of the chain's translations
/// (placements after the first, bars, DH offsets, prismatic travel). Infinite
/// for unbounded prismatic joints.
template <class Chain_, class S> S reach_bound(const Model<Chain_, S>& model) noexcept {
  using std::abs;
  S r(0);
  for (std::size_t i = 0; i < Chain_::n_joints; ++i) {
    const JointModel<S>& j = model.joints[i];
    if (i > 0) r += j.p0.norm();
    r += j.bar.norm() + abs(j.dh_d) + abs(j.dh_r);
    const int k = Chain_::dof_index[i];
    if (k >= 0 && (Chain_::kinds[i] == JointKind::prismatic || Chain_::kinds[i] == JointKind::dh_prismatic)) {
      const S lo = abs(model.q_lower(k)), hi = abs(model.q_upper(k));
      r += lo > hi ? lo : hi;
    }
  }
  return r;
}

/// Whether a tip task's target lies provably beyond the reach (tolerance and
/// rounding allowed for). Other tasks are never provably unreachable here.
template <class Chain_, class S, class Task>
bool beyond_reach(const Model<Chain_, S>& model, const S& reach, const Task& task, const S& tol) noexcept {
  using T = std::remove_cvref_t<Task>;
  const S margin = reach * S(1e-9) + tol + S(16) * std::numeric_limits<S>::epsilon() * reach;
  if constexpr (std::is_same_v<T, PoseTask<S>>) {
    return (task.X_target.p - model.joints[0].p0).norm() > reach + margin;
  } else if constexpr (std::is_same_v<T, PositionTask<S>>) {
    return (task.p_target - model.joints[0].p0).norm() > reach + margin;
  } else {
    return false;
  }
}

/// One LM descent from q_seed (see solve_ik).
template <class Chain_, class Scalar_, class... Tasks>
IkResult<Scalar_, Chain_::dof> solve_ik_once(const Model<Chain_, Scalar_>& model,
                                             Data<Chain_, Scalar_>& data,
                                             const Vec<Scalar_, Chain_::dof>& q_seed,
                                             const IkOptions<Scalar_>& options, const Tasks&... tasks) noexcept {
  using S = Scalar_;
  constexpr int N = Chain_::dof;
  constexpr int R = (Tasks::rows + ... + 0);
  static_assert(sizeof...(Tasks) > 0, "at least one task");
  static_assert(N <= 64, "IkOptions::locked has 64 bits");
  static_assert((IkTask<Tasks, Model<Chain_, S>, Data<Chain_, S>> && ...), "tasks model IkTask");
  using Q = Vec<S, N>;

  IkResult<S, N> result;
  const Q seed = q_seed;
  result.q = model.clamp(seed);
  Mat<S, R, 1> e;
  Mat<S, R, N> J;

  forward_kinematics(model, data, result.q);
  detail::StackError<S> err = detail::evaluate_stack(model, data, e, J, tasks...);
  result.position_error = err.position;
  result.rotation_error = err.rotation;
  if (!detail::all_finite(seed) || !detail::is_finite(err.cost) || !detail::all_finite(J)) {
    result.status = IkStatus::invalid_input;
    return result;
  }
  {
    const S reach = detail::reach_bound(model);
    if (detail::is_finite(reach) && (detail::beyond_reach(model, reach, tasks, options.tolerance_position) || ...)) {
      result.status = IkStatus::out_of_reach;
      return result;
    }
  }

  const auto converged = [&](const detail::StackError<S>& x) {
    return x.position <= options.tolerance_position && x.rotation <= options.tolerance_rotation;
  };
  S lambda = options.damping;
  const S lambda_max = S(1e8);
  result.status = IkStatus::no_convergence;
  // Every tried step is one iteration (one FK and task evaluation), accepted
  // or not, so max_iterations bounds the work exactly.
  Q g;
  Mat<S, N, N> H;
  Eigen::Matrix<bool, N, 1> frozen = Eigen::Matrix<bool, N, 1>::Constant(false);  // set before use (linearised); initialised for -Wmaybe-uninitialized
  bool linearised = false;  // g, H and the active set belong to the current q
  // Stagnation: accepted steps that cut the cost by less than this share, five
  // in a row, mean the error cannot be driven to zero (an unreachable target).
  const S stall_share = S(100) * std::numeric_limits<S>::epsilon() > S(1e-8)
                            ? S(100) * std::numeric_limits<S>::epsilon() : S(1e-8);
  int stalls = 0;
  // Stuck: held by the limits if the descent direction pushes a joint (not
  // locked) that sits at a limit further out; otherwise singular.
  const auto stuck_status = [&] {
    Q g_now;
    detail::transpose_times(J, e, g_now);
    for (int k = 0; k < N; ++k) {
      if (((options.locked >> k) & 1ull) != 0) continue;
      if ((result.q(k) <= model.q_lower(k) && g_now(k) < S(0)) || (result.q(k) >= model.q_upper(k) && g_now(k) > S(0)))
        return IkStatus::joint_limit;
    }
    return IkStatus::singular;
  };
  for (int it = 0; it < options.max_iterations; ++it) {
    if (converged(err)) break;
    if (lambda >= lambda_max) {  // no step, however short, reduces the error
      result.status = stuck_status();
      break;
    }
    if (!linearised) {
      detail::transpose_times(J, e, g);  // descent direction of the cost
      detail::gram(J, H);
      // Active set: a joint at a limit that the step would push further out stays put.
      for (int k = 0; k < N; ++k)
        frozen(k) = ((options.locked >> k) & 1ull) != 0 ||
                    (result.q(k) <= model.q_lower(k) && g(k) < S(0)) ||
                    (result.q(k) >= model.q_upper(k) && g(k) > S(0));
      linearised = true;
    }
    // The damped normal equations, frozen joints' rows and columns cut out
    // (element by element: these loops cost far less to compile than Eigen's
    // block expressions, and give the same numbers).
    Mat<S, N, N> A = H;
    Q dq = g;
    for (int k = 0; k < N; ++k) {
      A(k, k) += lambda * (S(1) + H(k, k));
      if (frozen(k)) {
        for (int m = 0; m < N; ++m) A(k, m) = A(m, k) = S(0);
        A(k, k) = S(1);
        dq(k) = S(0);
      }
    }
    if (!detail::cholesky_solve(A, dq) || !detail::all_finite(dq)) {
      lambda *= S(10);
      continue;
    }
    S step(0);  // the largest joint step, shortened to max_step
    for (int k = 0; k < N; ++k) {
      using std::abs;
      step = abs(dq(k)) > step ? abs(dq(k)) : step;
    }
    const S shrink = step > options.max_step ? options.max_step / step : S(1);
    Q q_step;
    for (int k = 0; k < N; ++k) q_step(k) = result.q(k) + dq(k) * shrink;  // ·1 is exact
    const Q q_new = model.clamp(q_step);
    result.iterations = it + 1;
    forward_kinematics(model, data, q_new);
    Mat<S, R, 1> e_new;
    Mat<S, R, N> J_new;
    const detail::StackError<S> err_new = detail::evaluate_stack(model, data, e_new, J_new, tasks...);
    if (detail::is_finite(err_new.cost) && err_new.cost < err.cost) {
      stalls = err.cost - err_new.cost < stall_share * err.cost ? stalls + 1 : 0;
      result.q = q_new;
      e = e_new;
      J = J_new;
      err = err_new;
      lambda = lambda * S(0.3) < S(1e-12) ? S(1e-12) : lambda * S(0.3);
      linearised = false;
      if (stalls >= 5 && !converged(err)) {
        result.status = stuck_status();
        break;
      }
    } else {
      lambda *= S(10);
    }
  }
  if (result.status == IkStatus::no_convergence && converged(err)) result.status = IkStatus::converged;
  result.position_error = err.position;
  result.rotation_error = err.rotation;
  return result;
}

/// q with every joint (not locked) moved at least options.seed_margin of its
/// range inside its limits (finite limits only; NaN stays NaN and is refused
/// by the descent).
template <class Chain_, class S>
Vec<S, Chain_::dof> inside_margin(const Model<Chain_, S>& model, Vec<S, Chain_::dof> q,
                                  const IkOptions<S>& options) noexcept {
  const S f = options.seed_margin;
  if (!(f > S(0))) return q;
  const S share = f < S(0.5) ? f : S(0.5);
  for (int k = 0; k < Chain_::dof; ++k) {
    const S lo = model.q_lower(k), hi = model.q_upper(k);
    if (((options.locked >> k) & 1ull) != 0 || !detail::is_finite(lo) || !detail::is_finite(hi)) continue;
    const S a = lo + share * (hi - lo), b = hi - share * (hi - lo);
    if (q(k) < a) q(k) = a;
    else if (q(k) > b) q(k) = b;
  }
  return q;
}

/// The k-th spread seed: a golden-ratio sequence per joint inside the limits.
template <class Chain_, class S> Vec<S, Chain_::dof> spread_seed(const Model<Chain_, S>& model, int k) noexcept {
  Vec<S, Chain_::dof> q;
  for (int j = 0; j < Chain_::dof; ++j) {
    const double a = 0.6180339887498949 * (k + 1) + 0.7548776662466927 * (j + 1) * (k + 1);
    const double frac = a - static_cast<double>(static_cast<long long>(a));
    // Unbounded sides (±inf limits) are spread over one turn instead.
    const S lo = detail::is_finite(model.q_lower(j)) ? model.q_lower(j) : S(-pi_v<S>);
    const S hi = detail::is_finite(model.q_upper(j)) ? model.q_upper(j) : S(pi_v<S>);
    q(j) = lo <= hi ? lo + S(frac) * (hi - lo) : model.clamp(Vec<S, Chain_::dof>::Zero())(j);
  }
  return q;
}

}  // namespace detail

/// Solves for q such that every task reaches its target, starting from q_seed
/// (then from options.restarts spread seeds if that descent gets stuck).
/// Never allocates, never throws; see IkStatus for the outcomes. data is left
/// at the returned configuration.
template <class Chain_, class Scalar_, class DerivedQ, class... Tasks>
IkResult<Scalar_, Chain_::dof> solve_ik(const Model<Chain_, Scalar_>& model,
                                        Data<Chain_, Scalar_>& data,
                                        const Eigen::MatrixBase<DerivedQ>& q_seed,
                                        const IkOptions<Scalar_>& options, const Tasks&... tasks) noexcept {
  const Vec<Scalar_, Chain_::dof> seed = detail::inside_margin(model, Vec<Scalar_, Chain_::dof>(q_seed), options);
  IkResult<Scalar_, Chain_::dof> best = detail::solve_ik_once(model, data, seed, options, tasks...);
  int iterations = best.iterations;
  const auto stuck = [](const IkResult<Scalar_, Chain_::dof>& x) {
    return x.status != IkStatus::converged && x.status != IkStatus::invalid_input && x.status != IkStatus::out_of_reach;
  };
  const auto spread_k = [&](int k) {
    Vec<Scalar_, Chain_::dof> q = detail::spread_seed(model, k);
    for (int j = 0; j < Chain_::dof; ++j)
      if ((options.locked >> j) & 1ull) q(j) = seed(j);
    return q;
  };
  // Rank the first candidates by their task error.
  constexpr int max_candidates = 64;
  std::array<int, max_candidates> order{};
  int ranked = 0;
  if (options.restarts > 0 && stuck(best)) {
    std::array<Scalar_, max_candidates> cost{};
    const int n = options.restart_candidates < max_candidates ? options.restart_candidates : max_candidates;
    constexpr int R = (Tasks::rows + ... + 0);
    Mat<Scalar_, R, 1> e;
    Mat<Scalar_, R, Chain_::dof> J;
    for (int k = 0; k < n; ++k) {
      forward_kinematics(model, data, spread_k(k));
      const Scalar_ c = detail::evaluate_stack(model, data, e, J, tasks...).cost;
      detail::insert_ranked(order, cost, ranked, k, detail::is_finite(c) ? c : std::numeric_limits<Scalar_>::infinity());
    }
  }
  for (int k = 0; k < options.restarts && stuck(best); ++k) {
    const Vec<Scalar_, Chain_::dof> spread = spread_k(k < ranked ? order[static_cast<std::size_t>(k)] : k);
    IkResult<Scalar_, Chain_::dof> r = detail::solve_ik_once(model, data, spread, options, tasks...);
    iterations += r.iterations;
    const auto score = [](const IkResult<Scalar_, Chain_::dof>& x) { return x.position_error + x.rotation_error; };
    if (r.status == IkStatus::converged || score(r) < score(best)) best = r;
  }
  best.iterations = iterations;
  forward_kinematics(model, data, best.q);
  return best;
}

}  // namespace legkit
