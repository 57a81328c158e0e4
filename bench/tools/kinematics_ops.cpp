// Runs one kinematics operation N times on 64 cycled seeded configurations,
// for counting its instructions under an instruction counter (valgrind
// cachegrind: the difference of two run lengths, so start-up cancels; see
// scripts/bench-report --instructions).
// Usage: legkit_kinematics_ops fk|jacobian|com|com_jacobian fumanoid|op3 legkit|hand double|float N
#include "../handwritten_fumanoid.hpp"
#include "../handwritten_op3.hpp"

#include "support/chains.hpp"

#include "legkit/chain/center_of_mass.hpp"
#include "legkit/chain/jacobian.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace legkit;

namespace {

// Each operation in a function of its own, as at a user's call site.
template <class Chain_, class S> struct Ops {
  [[gnu::noinline]] static S fk(const Model<Chain_, S>& m, Data<Chain_, S>& d, const Vec<S, Chain_::dof>& q) {
    return forward_kinematics(m, d, q).p.x();
  }
  [[gnu::noinline]] static S jac(const Model<Chain_, S>& m, Data<Chain_, S>& d, const Vec<S, Chain_::dof>& q,
                                 Mat<S, 6, Chain_::dof>& J) {
    return jacobian(m, d, q, J).p.x();
  }
  [[gnu::noinline]] static S com(const Model<Chain_, S>& m, Data<Chain_, S>& d, const Vec<S, Chain_::dof>& q) {
    return center_of_mass(m, d, q).x();
  }
  [[gnu::noinline]] static S com_jac(const Model<Chain_, S>& m, Data<Chain_, S>& d, const Vec<S, Chain_::dof>& q,
                                     Mat<S, 3, Chain_::dof>& J) {
    return com_jacobian(m, d, q, J).x();
  }
  template <class Hand> [[gnu::noinline]] static S hand_fk(Hand& h, const Vec<S, Chain_::dof>& q) { return h.fk(q).p.x(); }
  template <class Hand>
  [[gnu::noinline]] static S hand_jac(Hand& h, const Vec<S, Chain_::dof>& q, Mat<S, 6, Chain_::dof>& J) {
    return h.jacobian(q, J).p.x();
  }
  template <class Hand> [[gnu::noinline]] static S hand_com(Hand& h, const Vec<S, Chain_::dof>& q) { return h.com(q).x(); }
  template <class Hand>
  [[gnu::noinline]] static S hand_com_jac(Hand& h, const Vec<S, Chain_::dof>& q, Mat<S, 3, Chain_::dof>& J) {
    return h.com_jacobian(q, J).x();
  }
};

template <class Chain_, class S, class Hand>
int run(const ChainGeometry<Chain_, double>& g, const std::string& op, bool hand_written, long n) {
  using O = Ops<Chain_, S>;
  const Model<Chain_, S> model(g);
  Data<Chain_, S> data;
  Hand hand(model);
  std::mt19937 rng(64);
  std::vector<Vec<S, Chain_::dof>> qs;
  for (int i = 0; i < 64; ++i) qs.push_back(testing::random_configuration(model, rng));
  Mat<S, 6, Chain_::dof> J;
  Mat<S, 3, Chain_::dof> Jc;
  const int k = op == "fk" ? 0 : op == "jacobian" ? 1 : op == "com" ? 2 : op == "com_jacobian" ? 3 : -1;
  if (k < 0) return 2;
  volatile double sink = 0;
  for (long i = 0; i < n; ++i) {
    const auto& q = qs[static_cast<std::size_t>(i % 64)];
    S v{};
    if (k == 0) v = hand_written ? O::hand_fk(hand, q) : O::fk(model, data, q);
    if (k == 1) v = (hand_written ? O::hand_jac(hand, q, J) : O::jac(model, data, q, J)) + J(0, 1);
    if (k == 2) v = hand_written ? O::hand_com(hand, q) : O::com(model, data, q);
    if (k == 3) v = (hand_written ? O::hand_com_jac(hand, q, Jc) : O::com_jac(model, data, q, Jc)) + Jc(0, 1);
    sink = sink + double(v);
  }
  return 0;
}

template <class S> int run_leg(const std::string& leg, const std::string& op, bool hand, long n) {
  if (leg == "fumanoid")
    return run<fumanoid::LegChain, S, bench::HandwrittenFumanoidLeg<S>>(fumanoid::leg_geometry<double>(Side::left), op, hand, n);
  if (leg == "op3") return run<op3::LegChain, S, bench::HandwrittenOp3Leg<S>>(op3::leg_geometry<double>(Side::left), op, hand, n);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s fk|jacobian|com|com_jacobian fumanoid|op3 legkit|hand double|float N\n", argv[0]);
    return 2;
  }
  const std::string op = argv[1], leg = argv[2], impl = argv[3], scalar = argv[4];
  const long n = std::atol(argv[5]);
  const bool hand = impl == "hand";
  const int rc = scalar == "float" ? run_leg<float>(leg, op, hand, n) : run_leg<double>(leg, op, hand, n);
  if (rc != 0) std::fprintf(stderr, "unknown operation, leg or scalar\n");
  return rc;
}
