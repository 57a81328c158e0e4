// Newton refinement of a near solution on the exact chain (thesis §5.2's
// Jacobian, full steps): a closed-form IK of an idealised leg lands within a
// fraction of a millimetre; two or three steps remove the rest.
#pragma once

#include "legkit/chain/jacobian.hpp"
#include "legkit/core/small_linear.hpp"
#include "legkit/ik/leg_ik_result.hpp"

namespace legkit {

template <class Scalar_> struct RefineResult {
  bool converged = false;
  int steps = 0;               ///< Newton steps taken
  Scalar_ position_error{};    ///< m, at the returned q
  Scalar_ rotation_error{};    ///< rad (sine of the angle; equal to it at these sizes)
};

template <class Scalar_> struct NewtonOptions {
  int max_steps = 8;
  /// m and rad; default the leg IK's tolerance, the FK's rounding level: what Newton steps can reach.
  Scalar_ tolerance_position = detail::leg_ik_tolerance<Scalar_>();
  Scalar_ tolerance_rotation = detail::leg_ik_tolerance<Scalar_>();
  /// rad: a larger joint step ends the refinement (not converged); assumed:
  /// the closed-form seed lies far nearer than that.
  Scalar_ max_step = Scalar_(0.2);
  /// Damping λ of the normal equations; assumed: far below a leg's singular values.
  Scalar_ damping = Scalar_(1e-6);
  /// data already holds the FK of q (the caller's last FK there): the first
  /// FK is skipped.
  bool data_current = false;
};

/// Newton steps q <- q + J⁻¹·e (damped least squares with a tiny λ) on a
/// square (6-DoF) chain until the tip pose is within tolerance of X_target, at
/// most max_steps. On a singular or too large step q keeps its last value and
/// converged is false. q stays finite; joint limits are the caller's to check.
/// Postcondition: data holds the FK of the returned q. Never allocates, never throws.
template <class Chain_, class Scalar_>
RefineResult<Scalar_> newton_refine(const Model<Chain_, Scalar_>& model, Data<Chain_, Scalar_>& data,
                                    const Pose<Scalar_>& X_target, Vec<Scalar_, Chain_::dof>& q,
                                    const NewtonOptions<Scalar_>& o) noexcept {
  static_assert(Chain_::dof == 6, "Newton steps need a square Jacobian: a 6-DoF chain");
  using S = Scalar_;
  RefineResult<S> out;
  Mat<S, 6, 6> J, A;
  Vec<S, 6> e;
  for (;;) {
    const Pose<S>& X = out.steps == 0 && o.data_current ? data.X_BaseTip() : forward_kinematics(model, data, q);
    const Mat3<S> M = X_target.R * X.R.transpose();  // the remaining rotation, base frame
    e.template head<3>() = X_target.p - X.p;
    e.template tail<3>() = S(0.5) * Vec3<S>(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
    out.position_error = e.template head<3>().norm();
    out.rotation_error = e.template tail<3>().norm();
    out.converged = out.position_error <= o.tolerance_position && out.rotation_error <= o.tolerance_rotation &&
                    M.trace() > S(1);  // |angle| < π/2: the sine above is the angle's
    if (out.converged || out.steps >= o.max_steps) return out;
    tip_jacobian(data, J);
    // Damped least squares with a tiny λ: Newton's step where J is regular, bounded at the straight leg.
    detail::gram(J, A);
    for (int k = 0; k < 6; ++k) A(k, k) += o.damping * o.damping;
    Vec<S, 6> dq;
    detail::transpose_times(J, e, dq);
    if (!detail::cholesky_solve(A, dq)) return out;  // not positive definite: no step
    const S step = dq.template lpNorm<Eigen::Infinity>();
    if (!detail::is_finite(step) || step > o.max_step) return out;
    q += dq;
    ++out.steps;
  }
}

}  // namespace legkit
