// The benchmarks' KDL peer (support/kdl_minimal.hpp: fixed placements folded
// into the segment frames) computes what the one-segment-per-placement bridge
// chain and legkit compute: tip pose and 6×N Jacobian on seeded random
// configurations, for the reference legs (both sides) and the synthetic chain
// with every joint kind and rotated placements. And it is minimal: one
// segment per KDL joint, plus at most the base placement.
#include "support/chains.hpp"
#include "support/kdl_minimal.hpp"

#include "legkit/chain/jacobian.hpp"
#include "legkit/robots/op3.hpp"

#include <doctest/doctest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

using namespace legkit;
using namespace legkit::testing;

namespace {

double pose_difference(const Pose<double>& a, const Pose<double>& b) {
  return std::max((a.p - b.p).norm(), (a.R - b.R).norm());
}

template <class Chain_> void check_minimal_chain(const ChainGeometry<Chain_, double>& g, unsigned seed) {
  constexpr int N = Chain_::dof;
  const Model<Chain_, double> model(g);
  Data<Chain_, double> data;
  const KdlChain minimal = make_kdl_minimal_chain(model);
  const KdlChain bridge = make_kdl_chain(model);
  const unsigned joints = minimal.chain.getNrOfJoints();
  CHECK(joints == bridge.chain.getNrOfJoints());
  CHECK(minimal.dof_of_joint == bridge.dof_of_joint);
  CHECK(minimal.chain.getNrOfSegments() <= joints + 1);
  CHECK(minimal.chain.getNrOfSegments() < bridge.chain.getNrOfSegments());
  KDL::ChainFkSolverPos_recursive fk_minimal(minimal.chain), fk_bridge(bridge.chain);
  KDL::ChainJntToJacSolver jac_minimal(minimal.chain);
  KDL::Jacobian Jk(joints);
  std::mt19937 rng(seed);
  double worst_bridge = 0, worst_legkit = 0, worst_jacobian = 0;
  for (int n = 0; n < 2000; ++n) {
    const auto q = random_configuration(model, rng);
    Mat<double, 6, N> J;
    const Pose<double> X = jacobian(model, data, q, J);
    const KDL::JntArray qk = minimal.expand(q);
    KDL::Frame F_minimal, F_bridge;
    REQUIRE(fk_minimal.JntToCart(qk, F_minimal) >= 0);
    REQUIRE(fk_bridge.JntToCart(qk, F_bridge) >= 0);
    REQUIRE(jac_minimal.JntToJac(qk, Jk) >= 0);
    worst_bridge = std::max(worst_bridge, pose_difference(from_kdl(F_minimal), from_kdl(F_bridge)));
    worst_legkit = std::max(worst_legkit, pose_difference(from_kdl(F_minimal), X));
    // KDL's Jacobian is of the tip frame's origin, in the base frame: legkit's.
    worst_jacobian = std::max(worst_jacobian, (minimal.template contract<N>(Jk) - J).cwiseAbs().maxCoeff());
  }
  INFO("minimal vs bridge " << worst_bridge << ", vs legkit " << worst_legkit << ", Jacobian " << worst_jacobian);
  CHECK(worst_bridge <= 1e-12);
  CHECK(worst_legkit <= 1e-12);
  CHECK(worst_jacobian <= 1e-12);
}

}  // namespace

TEST_CASE("KDL minimal chain equals the bridge chain and legkit: FUmanoid leg, both sides") {
  check_minimal_chain(fumanoid::leg_geometry<double>(fumanoid::Side::left), 1);
  check_minimal_chain(fumanoid::leg_geometry<double>(fumanoid::Side::right), 2);
}

TEST_CASE("KDL minimal chain equals the bridge chain and legkit: OP3 leg, both sides") {
  check_minimal_chain(op3::leg_geometry<double>(op3::Side::left), 3);
  check_minimal_chain(op3::leg_geometry<double>(op3::Side::right), 4);
}

TEST_CASE("KDL minimal chain equals the bridge chain and legkit: standard 6-DoF leg, synthetic chain") {
  check_minimal_chain(six_dof_leg_geometry(), 5);
  for (unsigned seed = 10; seed < 15; ++seed) check_minimal_chain(synthetic_geometry(seed), seed);
}

TEST_CASE("FK's placement classes (none, along x, y or z, general) all match KDL") {
  // The 6-DoF leg with its offsets moved onto every axis class FK distinguishes.
  auto g = six_dof_leg_geometry();
  g.joints[1].origin = {0.02, 0.0, 0.0, 0, 0, 0};
  g.joints[3].origin = {0.0, -0.03, 0.0, 0, 0, 0};
  g.joints[5].origin = {0.01, 0.0, -0.02, 0, 0, 0.3};
  const Model<SixDofLeg, double> model(g);
  using legkit::detail::Translation;
  CHECK(model.joints[0].p0_kind == Translation::general);
  CHECK(model.joints[1].p0_kind == Translation::x);
  CHECK(model.joints[2].p0_kind == Translation::zero);
  CHECK(model.joints[3].p0_kind == Translation::y);
  CHECK(model.joints[4].p0_kind == Translation::z);
  CHECK(model.joints[5].p0_kind == Translation::general);
  check_minimal_chain(g, 6);
}

TEST_CASE("KDL minimal chains have the segment counts a URDF parse gives: FUmanoid 10, OP3 7") {
  // FUmanoid: base placement + 5 revolute + 2 parallelograms (2 KDL joints each).
  CHECK(make_kdl_minimal_chain(Model<fumanoid::LegChain, double>(fumanoid::leg_geometry<double>(Side::left)))
            .chain.getNrOfSegments() == 1 + 5 + 2 * 2);
  // OP3: base placement + 6 revolute, the sole folded into the last.
  CHECK(make_kdl_minimal_chain(Model<op3::LegChain, double>(op3::leg_geometry<double>(Side::left)))
            .chain.getNrOfSegments() == 1 + 6);
}
