// The leg IKs (ik/leg_ik.hpp, generated from the chain type) of the three
// robots, with calibrations moved by up to 2 cm, and the numeric solve_ik
// (chain/numeric_ik.hpp) on the same chains: fuzzed targets (plausible poses
// near the stance, far ones, NaN/inf, matrices that are no rotation), modes,
// warm-start seeds (the last answer, NaN, far, beyond the limits), and the
// numeric solver's seeds and options. Oracles (the README's promises): q always finite and
// inside the limits; "ok" only when the real chain's FK of q meets the
// target (within the solver's own tolerance); bounded work (libFuzzer's
// timeout).
#include "fuzz_support.hpp"
#include "legkit/chain/forward_kinematics.hpp"
#include "legkit/chain/numeric_ik.hpp"
#include "legkit/core/rotation.hpp"
#include "legkit/ik/leg_ik.hpp"
#include "legkit/robots/fumanoid.hpp"
#include "legkit/robots/op3.hpp"
#include "legkit/robots/unitree_g1.hpp"

namespace {

using legkit::fuzz::Input;

template <class S, int N> bool inside(const legkit::Vec<S, N>& q, const legkit::Vec<S, N>& lo, const legkit::Vec<S, N>& hi) {
  for (int k = 0; k < N; ++k)
    if (!std::isfinite(q(k)) || q(k) < lo(k) || q(k) > hi(k)) return false;
  return true;
}

/// A target pose: mostly near the leg's q = 0 tip (±15 cm, ±0.6 rad), else hostile.
template <class S> legkit::Pose<S> target(Input& in, const legkit::Pose<S>& X0) {
  legkit::Pose<S> X = X0;
  if (in.flag()) {  // plausible
    X.p += legkit::Vec3<S>(in.plausible<S>(-0.15, 0.15), in.plausible<S>(-0.15, 0.15), in.plausible<S>(0.0, 0.2));
    X.R = legkit::rpy(in.plausible<S>(-0.6, 0.6), in.plausible<S>(-0.6, 0.6), in.plausible<S>(-0.6, 0.6)) * X0.R;
  } else {
    X.p = in.vector<S, 3>(-2.0, 2.0);
    if (in.flag())
      for (int k = 0; k < 9; ++k) X.R(k) = in.number<S>(-2.0, 2.0);  // often no rotation at all
    else
      X.R = legkit::rpy(in.number<S>(-7.0, 7.0), in.number<S>(-7.0, 7.0), in.number<S>(-7.0, 7.0));
  }
  return X;
}

template <class Chain, class S> void leg(Input& in, legkit::ChainGeometry<Chain, double> g) {
  // A calibration: every placement moved by up to 2 cm (the IK must follow the numbers).
  if (in.flag())
    for (auto& j : g.joints) {
      j.origin.x += in.plausible<double>(-0.02, 0.02);
      j.origin.y += in.plausible<double>(-0.02, 0.02);
      j.origin.z += in.plausible<double>(-0.02, 0.02);
    }
  const legkit::Model<Chain, S> model(g);
  legkit::Data<Chain, S> data;
  using Q = legkit::Vec<S, Chain::dof>;
  legkit::forward_kinematics(model, data, Q::Zero());
  const legkit::Pose<S> X0 = data.X_BaseTip();
  legkit::LegIk<Chain, S> ik(g);
  Q last = ik.model().clamp(Q::Zero());
  for (int call = 0; call < 4 && !in.empty(); ++call) {
    const legkit::Pose<S> X = target<S>(in, X0);
    const auto mode = in.flag() ? legkit::LegIkMode::nearest : legkit::LegIkMode::exact;
    // Cold, or warm from the last answer or a fuzzed seed (NaN, far, outside the limits).
    Q q_warm = ik.model().clamp(Q::Zero());
    const int how = in.integer(0, 2);
    if (how == 2)
      for (int k = 0; k < Chain::dof; ++k) q_warm(k) = in.number<S>(-7.0, 7.0);
    const auto r = how == 0 ? ik.solve(X, mode) : ik.solve(X, mode, how == 1 ? last : q_warm);
    LEGKIT_FUZZ_REQUIRE(inside(r.q, model.q_lower, model.q_upper));
    LEGKIT_FUZZ_REQUIRE(!r.warm || r.ok());
    last = r.q;
    if (r.ok()) {
      legkit::forward_kinematics(model, data, r.q);
      const S slack = S(4) * ik.tolerance + S(sizeof(S) == 4 ? 1e-5 : 1e-12);
      LEGKIT_FUZZ_REQUIRE((data.X_BaseTip().p - X.p).norm() <= slack);
      LEGKIT_FUZZ_REQUIRE((data.X_BaseTip().R - X.R).norm() <= S(4) * slack);
    }
  }
  // The numeric IK on the same chain, fuzzed seed and options.
  legkit::IkOptions<S> o;
  o.max_iterations = in.integer(1, 200);
  o.restarts = in.integer(0, 4);
  if (in.flag()) o.damping = in.number<S>(1e-8, 1.0);
  if (in.flag()) o.max_step = in.number<S>(1e-3, 2.0);
  const S tol = sizeof(S) == 4 ? S(1e-4) : S(1e-8);
  o.tolerance_position = o.tolerance_rotation = tol;
  Q seed;
  for (int k = 0; k < Chain::dof; ++k) seed(k) = in.flag() ? in.number<S>(-4.0, 4.0) : S(0);
  legkit::PoseTask<S> task;
  task.X_target = target<S>(in, X0);
  if (in.flag()) o.seed_margin = in.number<S>(-1.0, 1.0);  // read last: the corpus' earlier fields keep their meaning
  if (in.flag()) o.restart_candidates = in.integer(-4, 80);
  const auto r = legkit::solve_ik(model, data, seed, o, task);
  LEGKIT_FUZZ_REQUIRE(inside(r.q, model.q_lower, model.q_upper));
  if (r.ok()) {
    legkit::forward_kinematics(model, data, r.q);
    LEGKIT_FUZZ_REQUIRE((data.X_BaseTip().p - task.X_target.p).norm() <= S(4) * tol);
  }
}

template <class S> void run(Input& in) {
  const auto side = in.flag() ? legkit::Side::left : legkit::Side::right;
  switch (in.integer(0, 2)) {
    case 0: leg<legkit::fumanoid::LegChain, S>(in, legkit::fumanoid::leg_geometry<double>(side)); break;
    case 1: leg<legkit::op3::LegChain, S>(in, legkit::op3::leg_geometry<double>(side)); break;
    default: leg<legkit::unitree_g1::LegChain, S>(in, legkit::unitree_g1::leg_geometry<double>(side)); break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  legkit::fuzz::with_scalar(in, []<class S>(Input& in) { run<S>(in); });
  return 0;
}
