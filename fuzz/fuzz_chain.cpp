// FK, Jacobian, CoM and CoM Jacobian (chain/*.hpp, public API only) on fuzzed
// models of a chain with every joint kind. Oracles: no crash or UB for any
// numbers; for a plausible model (lengths within 1 m, angles within 2π, masses
// in [1e-3, 10] kg) and a finite q within 10 rad, every output is finite and
// every body rotation orthonormal, and the model passes check(); for any
// numbers check() accepts (chain/model_check.hpp) and |q| <= 1e3 (a prismatic
// joint's 1e30 m is out of any model), every output is finite.
#include "fuzz_support.hpp"
#include "legkit/chain/model_check.hpp"
#include "legkit/chain/center_of_mass.hpp"
#include "legkit/chain/forward_kinematics.hpp"
#include "legkit/chain/jacobian.hpp"
#include "legkit/chain/model.hpp"

namespace {
using FuzzChain = legkit::Chain<legkit::Revolute<legkit::Axis::Z, -1>, legkit::Prismatic<legkit::Axis::X>,
                                legkit::DhRevolute, legkit::Parallelogram<legkit::Axis::X, -1>, legkit::Fixed,
                                legkit::Revolute<legkit::Axis::Y>, legkit::DhPrismatic,
                                legkit::Parallelogram<legkit::Axis::Z>, legkit::Fixed>;

template <class S> void run(legkit::fuzz::Input& in) {
  const bool plausible = in.flag();
  const auto num = [&](double lo, double hi) { return plausible ? in.plausible<S>(lo, hi) : in.number<S>(lo, hi); };
  legkit::ChainGeometry<FuzzChain, S> g{};
  g.base = {num(1e-3, 10.0), {num(-1, 1), num(-1, 1), num(-1, 1)}};
  for (auto& j : g.joints) {
    j.origin = {num(-1, 1), num(-1, 1), num(-1, 1), num(-6.3, 6.3), num(-6.3, 6.3), num(-6.3, 6.3)};
    j.dh = {num(-6.3, 6.3), num(-1, 1), num(-1, 1), num(-6.3, 6.3)};
    j.bar = {num(-1, 1), num(-1, 1), num(-1, 1)};
    const S a = num(-3.2, 3.2), b = num(-3.2, 3.2);
    j.limits = {a < b ? a : b, a < b ? b : a};
    j.body = {num(1e-3, 10.0), {num(-1, 1), num(-1, 1), num(-1, 1)}};
    j.bar_body = {num(1e-3, 10.0), {num(-1, 1), num(-1, 1), num(-1, 1)}};
  }
  const legkit::Model<FuzzChain, S> model(g);
  legkit::Data<FuzzChain, S> data;
  constexpr int N = FuzzChain::dof;
  legkit::Vec<S, N> q;
  for (int i = 0; i < N; ++i) q(i) = num(-10.0, 10.0);
  const auto X = legkit::forward_kinematics(model, data, q);
  legkit::Mat<S, 6, N> J;
  legkit::jacobian(model, data, q, J);
  const legkit::Vec3<S> c = legkit::center_of_mass(model, data, q);
  legkit::Mat<S, 3, N> J_com;
  legkit::com_jacobian(model, data, q, J_com);
  const bool accepted = legkit::check(g).ok() && legkit::check(model).ok();
  if (accepted && q.allFinite() && q.cwiseAbs().maxCoeff() <= S(1e3))
    LEGKIT_FUZZ_REQUIRE(X.p.allFinite() && X.R.allFinite() && J.allFinite() && c.allFinite() && J_com.allFinite());
  if (!plausible) return;  // hostile numbers: beyond the above, "no crash, no UB"
  LEGKIT_FUZZ_REQUIRE(accepted);
  LEGKIT_FUZZ_REQUIRE(X.p.allFinite() && X.R.allFinite() && J.allFinite() && c.allFinite() && J_com.allFinite());
  const S tol = std::is_same_v<S, float> ? S(1e-4) : S(1e-10);
  for (const auto& Xi : data.X_BaseBody)
    LEGKIT_FUZZ_REQUIRE((Xi.R.transpose() * Xi.R - legkit::Mat3<S>::Identity()).cwiseAbs().maxCoeff() <= tol);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  legkit::fuzz::Input in(data, size);
  legkit::fuzz::with_scalar(in, []<class S>(legkit::fuzz::Input& in) { run<S>(in); });
  return 0;
}
