// ZMP preview controller for the cart-table model (digest §5.3; Katayama et al. 1985,
// "Design of an optimal controller for a discrete-time system subject to previewable
// demand"; Kajita et al. 2003, ICRA, eqs. (10)–(13)): integral action on the ZMP error,
// state feedback and preview feedforward, u(k) = −G_i·Σe − G_x·x(k) − Σ_{j=1..N} G_p(j)·p_ref(k+j).
#pragma once

#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Core>

#include "legkit/core/policy_status.hpp"
#include "legkit/zmp/dare.hpp"
#include "legkit/zmp/lipm.hpp"
#include "legkit/zmp/zmp_error.hpp"

namespace legkit::zmp {

/// Design parameters. Defaults are Kajita et al. 2003's setting, except z_c, which
/// has no default on purpose (take it from the robot, e.g. robots/fumanoid.hpp).
template <class Scalar_>
struct PreviewConfig {
  Scalar_ dt_s = Scalar_(0.005);            ///< sample time (Kajita 2003)
  Scalar_ com_height_m = Scalar_(0);        ///< z_c, constant CoM height; must be set
  Scalar_ gravity_mps2 = legkit::gravity_v<Scalar_>;
  Scalar_ weight_zmp_error = Scalar_(1);    ///< Q_e (Kajita 2003); 0 or in [1e-12, 1e12]
  Scalar_ weight_state = Scalar_(0);        ///< Q_x on Δx, times identity (Kajita 2003: 0); 0 or in [1e-12, 1e12]
  Scalar_ weight_jerk = Scalar_(1e-6);      ///< R on Δu (Kajita 2003); in [1e-12, 1e12]
  Scalar_ preview_s = Scalar_(1.6);         ///< preview time; N = round(preview_s / dt) (Kajita 2003)
};

/// State of one axis: cart-table state (position m, velocity m/s, acceleration m/s²)
/// and the running sum of ZMP errors Σ(p − p_ref) [m·samples].
template <class Scalar_>
struct PreviewAxisState {
  Eigen::Matrix<Scalar_, 3, 1> x = Eigen::Matrix<Scalar_, 3, 1>::Zero();
  Scalar_ error_sum = Scalar_(0);
  /// At rest at position_m, no accumulated error. Cost: O(1).
  void reset(Scalar_ position_m = Scalar_(0)) noexcept {
    x << position_m, Scalar_(0), Scalar_(0);
    error_sum = Scalar_(0);
  }
};

/// What one step returns. On error the state is left unchanged, jerk = 0 and
/// zmp_m is the ZMP of the unchanged state (or 0 if that is not finite).
template <class Scalar_>
struct PreviewStep {
  Scalar_ jerk_mps3 = Scalar_(0);                                    ///< u(k)
  Eigen::Matrix<Scalar_, 3, 1> com = Eigen::Matrix<Scalar_, 3, 1>::Zero();  ///< x(k+1)
  Scalar_ zmp_m = Scalar_(0);                                        ///< C·x(k+1)
  ZmpError error = ZmpError::none;
  [[nodiscard]] bool ok() const noexcept { return error == ZmpError::none; }
};

namespace detail {

/// The model and the gains of the augmented system (e(k), Δx(k)) with input
/// Δu(k) (Katayama 1985), in the design scalar D. Why a function template of
/// its own: inside PreviewController::create these double expressions did not
/// depend on the controller's scalar, so every unit including this header
/// compiled them (0.15 s of GCC), even one that never builds a preview controller.
template <class D>
struct PreviewDesign {
  CartTableModel<D> model;
  D Gi;
  Eigen::Matrix<D, 1, 3> Gx;
  Eigen::Matrix<D, Eigen::Dynamic, 1> Gp;
  Eigen::Matrix<D, 4, 4> P;
  D dare_residual;
  int dare_iterations;
};

/// Checks cfg and designs in D (double, whatever the controller's scalar S; a
/// template parameter so that the body stays uncompiled until used). Errors:
/// those of PreviewController::create but bad_magnitude of the gains. Cost: one
/// DARE of the 4×4 system, then N gain products; allocates Gp once.
template <class D, class S>
[[nodiscard]] Result<PreviewDesign<D>> design_preview(const PreviewConfig<S>& cfg) {
  using std::isfinite;
  const auto model_d = CartTableModel<D>::create(
      D(cfg.dt_s), D(cfg.com_height_m), D(cfg.gravity_mps2));
  if (!model_d) return model_d.error();
  const D qe = D(cfg.weight_zmp_error), qx = D(cfg.weight_state);
  const D r = D(cfg.weight_jerk);
  if (!(isfinite(qe) && isfinite(qx) && isfinite(r)) || qe < 0 || qx < 0 || !(r > 0))
    return ZmpError::bad_weights;
  const auto in_band = [](D w, bool zero_ok) { return (zero_ok && w == D(0)) || (w >= D(1e-12) && w <= D(1e12)); };
  if (!in_band(qe, true) || !in_band(qx, true) || !in_band(r, false)) return ZmpError::bad_magnitude;
  const D n_real = D(cfg.preview_s) / D(cfg.dt_s);
  if (!isfinite(n_real) || n_real < D(0.5) || n_real > D(1e5)) return ZmpError::bad_horizon;
  const int N = int(std::lround(n_real));

  const CartTableModel<D>& m = *model_d;
  using Mat4 = Eigen::Matrix<D, 4, 4>;
  using Vec4 = Eigen::Matrix<D, 4, 1>;
  Mat4 At = Mat4::Zero();  // augmented state (e(k), Δx(k)), input Δu(k)
  At(0, 0) = D(1);
  At.template block<1, 3>(0, 1) = m.C * m.A;
  At.template block<3, 3>(1, 1) = m.A;
  Vec4 Bt;
  Bt(0) = m.C.dot(m.B);
  Bt.template tail<3>() = m.B;
  Mat4 Qt = Mat4::Zero();
  Qt(0, 0) = qe;
  Qt.template block<3, 3>(1, 1) = qx * Eigen::Matrix<D, 3, 3>::Identity();
  Eigen::Matrix<D, 1, 1> Rt;
  Rt(0, 0) = r;
  Eigen::Matrix<D, 4, 3> Ft;
  Ft.row(0) = m.C * m.A;
  Ft.template bottomRows<3>() = m.A;
  const Vec4 It = Vec4::UnitX();

  const auto dare = solve_dare<D, 4, 1>(At, Bt, Qt, Rt);
  if (!dare) return dare.error();
  const Mat4& P = dare->P;
  const D s_inv = D(1) / (r + Bt.dot(P * Bt));
  const Eigen::Matrix<D, 1, 4> BtP = Bt.transpose() * P;
  const D Gi = s_inv * BtP.dot(It);
  const Eigen::Matrix<D, 1, 3> Gx = s_inv * BtP * Ft;
  const Mat4 Ac = At - Bt * (s_inv * BtP * At);
  Eigen::Matrix<D, Eigen::Dynamic, 1> Gp(N);
  Gp(0) = -Gi;
  Vec4 X = -Ac.transpose() * P * It;
  for (int j = 1; j < N; ++j) {
    Gp(j) = s_inv * Bt.dot(X);
    X = Ac.transpose() * X;
  }
  if (!std::isfinite(Gi) || !Gx.allFinite() || !Gp.allFinite())
    return ZmpError::riccati_not_converged;
  return PreviewDesign<D>{m, Gi, Gx, std::move(Gp), P, dare->relative_residual, dare->iterations};
}

}  // namespace detail

/// Immutable gains of the preview controller; one object serves both axes.
/// Construction (create) solves the DARE in double whatever Scalar_ is, then
/// casts; it allocates G_p once. step() does not allocate and never throws.
/// Invariant: horizon() >= 1, all gains finite, closed loop stable.
template <class Scalar_>
class PreviewController {
 public:
  using Scalar = Scalar_;
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  /// Any vector view with unit or non-unit stride binds without a copy (a segment,
  /// a column or a row of a matrix, a mapped std::array); an arbitrary expression
  /// (e.g. 2 * v) would be evaluated into a temporary, which allocates.
  using Window = Eigen::Ref<const VectorX, 0, Eigen::InnerStride<>>;

  /// Checks the configuration, solves the Riccati equation and computes the gains.
  /// Errors: those of CartTableModel::create, bad_weights (Q < 0, R <= 0, not
  /// finite), bad_magnitude (a weight outside its band, or gains that the scalar
  /// cannot hold), bad_horizon (N outside 1 .. 10^5), riccati_not_converged.
  /// Cost: O(N) time and memory (at most 60 doublings of 4×4 matrices, then N
  /// gain products; N <= 10^5, i.e. at most 0.8 MB), allocates G_p once.
  [[nodiscard]] static Result<PreviewController> create(const PreviewConfig<Scalar>& cfg) {
    const auto design = detail::design_preview<double>(cfg);
    if (!design) return design.error();
    const auto Gi = design->Gi;
    const auto& Gx = design->Gx;
    const auto& Gp = design->Gp;

    PreviewController c;
    c.model_ = design->model.template cast<Scalar>();
    // The design is in double; a gain beyond the scalar's range would be inf in float.
    const double largest = double(std::numeric_limits<Scalar>::max()) * 1e-6;
    if (!(std::abs(Gi) <= largest) || !(Gx.cwiseAbs().maxCoeff() <= largest) || !(Gp.cwiseAbs().maxCoeff() <= largest))
      return ZmpError::bad_magnitude;
    c.Gi_ = Scalar(Gi);
    c.Gx_ = Gx.template cast<Scalar>();
    c.Gp_ = Gp.template cast<Scalar>();
    c.P_ = design->P;
    c.dare_residual_ = design->dare_residual;
    c.dare_iterations_ = design->dare_iterations;
    return c;
  }

  /// One control step of one axis. window(0) = p_ref(k), window(j) = p_ref(k+j) for
  /// j = 1..N; window.size() must be >= horizon() + 1 (extra samples are ignored).
  /// Advances state to k+1. Errors (state untouched): window_too_short,
  /// non_finite_state (also a finite state so large that the next state or its
  /// ZMP overflows), non_finite_reference. Subnormal components of the new
  /// state are flushed to 0. Every output is finite. Cost: O(N), one dot product
  /// of length N plus about 20 flops; no allocation.
  [[nodiscard]] PreviewStep<Scalar> step(const Window& window,
                                         PreviewAxisState<Scalar>& state) const noexcept {
    PreviewStep<Scalar> out;
    const Scalar zmp_now = model_.zmp(state.x);
    const bool state_finite = state.x.allFinite() && std::isfinite(state.error_sum) && std::isfinite(zmp_now);
    out.com = state_finite ? state.x : Vector3::Zero();
    out.zmp_m = state_finite ? zmp_now : Scalar(0);
    if (!state_finite) {
      out.error = ZmpError::non_finite_state;
      return out;
    }
    if (window.size() < horizon() + 1) {
      out.error = ZmpError::window_too_short;
      return out;
    }
    // Contiguous windows (the common case) take the vectorised path; Eigen cannot
    // vectorise a run-time inner stride.
    const Scalar feedforward =
        window.innerStride() == 1
            ? Gp_.dot(Eigen::Map<const VectorX>(window.data() + 1, horizon()))
            : Gp_.dot(window.segment(1, horizon()));
    // NaN/inf anywhere in the window propagates into the dot product, so one
    // check covers the whole window at no extra pass.
    if (!std::isfinite(feedforward) || !std::isfinite(window(0))) {
      out.error = ZmpError::non_finite_reference;
      return out;
    }
    const Scalar error_sum = state.error_sum + (out.zmp_m - window(0));
    const Scalar u = -Gi_ * error_sum - Gx_.dot(state.x) - feedforward;
    if (!std::isfinite(u) || !std::isfinite(error_sum)) {  // a finite but huge state
      out.error = ZmpError::non_finite_state;
      return out;
    }
    Vector3 next = model_.step(state.x, u);
    const Scalar zmp_next = model_.zmp(next);
    if (!next.allFinite() || !std::isfinite(zmp_next)) {
      out.error = ZmpError::non_finite_state;
      return out;
    }
    legkit::detail::flush_subnormals(next);
    state.x = next;
    state.error_sum = legkit::detail::flush_subnormal(error_sum);
    out.jerk_mps3 = u;
    out.com = next;
    out.zmp_m = zmp_next;
    return out;
  }

  [[nodiscard]] int horizon() const noexcept { return int(Gp_.size()); }
  [[nodiscard]] Scalar gain_integral() const noexcept { return Gi_; }                  ///< G_i
  [[nodiscard]] const Eigen::Matrix<Scalar, 1, 3>& gain_state() const noexcept { return Gx_; }  ///< G_x
  /// G_p(1..N) stored at indices 0..N−1. Note G_p(1) = −G_i.
  [[nodiscard]] const VectorX& gain_preview() const noexcept { return Gp_; }
  [[nodiscard]] const CartTableModel<Scalar>& model() const noexcept { return model_; }
  /// Riccati solution of the augmented 4×4 system, in double, and its quality.
  [[nodiscard]] const Eigen::Matrix<double, 4, 4>& riccati() const noexcept { return P_; }
  [[nodiscard]] double riccati_residual() const noexcept { return dare_residual_; }
  [[nodiscard]] int riccati_iterations() const noexcept { return dare_iterations_; }

 private:
  PreviewController() = default;
  CartTableModel<Scalar> model_{};
  Scalar Gi_ = Scalar(0);
  Eigen::Matrix<Scalar, 1, 3> Gx_ = Eigen::Matrix<Scalar, 1, 3>::Zero();
  VectorX Gp_;
  Eigen::Matrix<double, 4, 4> P_ = Eigen::Matrix<double, 4, 4>::Zero();
  double dare_residual_ = 0.0;
  int dare_iterations_ = 0;
};

}  // namespace legkit::zmp
