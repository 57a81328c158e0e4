// LegIk for the FUmanoid parallelogram leg (thesis §5.1; the file comment of
// leg_ik.hpp): fumanoid::LegIk on the chain geometry's numbers, every answer
// checked on the chain's FK.
#pragma once

#include "legkit/chain/numeric_ik.hpp"
#include "legkit/ik/fumanoid_leg_ik.hpp"
#include "legkit/ik/leg_ik_family.hpp"

namespace legkit {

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

  /// The six_dof family's warm-start call, for code written against any
  /// LegIk: the FUmanoid's closed form costs less than Newton steps from a
  /// seed (one FK check), so q_warm is not used and r.warm stays false.
  Result solve(const Pose<Scalar_>& X_TorsoSole, LegIkMode mode, const Configuration& /*q_warm*/) noexcept {
    return solve(X_TorsoSole, mode);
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
    return detail::meets_target(X_target, forward_kinematics(model_, data_, q), tolerance, res);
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
