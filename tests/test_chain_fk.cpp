// Forward kinematics against KDL (an independent implementation) on three
// chains, and the parallelogram invariant of the FUmanoid leg (thesis §4.1).
#include "support/chains.hpp"
#include "support/kdl_bridge.hpp"

#include "legkit/chain/forward_kinematics.hpp"

#include <doctest/doctest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

using namespace legkit;
using namespace legkit::testing;

namespace {

/// Largest position / rotation-matrix entry difference between every legkit
/// body frame and the matching KDL segment frame.
template <class Chain_, class Q>
double fk_difference(const Model<Chain_, double>& model, Data<Chain_, double>& data,
                     const KdlChain& kdl, KDL::ChainFkSolverPos_recursive& solver, const Q& q) {
  forward_kinematics(model, data, q);
  const KDL::JntArray qk = kdl.expand(q);
  double worst = 0;
  for (std::size_t i = 0; i < Chain_::n_joints; ++i) {
    KDL::Frame F;
    solver.JntToCart(qk, F, kdl.segments_to_body[i]);
    const Pose<double> X = from_kdl(F);
    worst = std::max(worst, (X.p - data.X_BaseBody[i].p).template lpNorm<Eigen::Infinity>());
    worst = std::max(worst, (X.R - data.X_BaseBody[i].R).template lpNorm<Eigen::Infinity>());
  }
  return worst;
}

template <class Chain_>
void check_against_kdl(const ChainGeometry<Chain_, double>& g, bool full_grid) {
  const Model<Chain_, double> model(g);
  Data<Chain_, double> data;
  const KdlChain kdl = make_kdl_chain(model);
  KDL::ChainFkSolverPos_recursive solver(kdl.chain);
  std::mt19937 rng(20261213);
  double worst = 0;
  for (int n = 0; n < 10000; ++n) worst = std::max(worst, fk_difference(model, data, kdl, solver, random_configuration(model, rng)));
  // The grid {0, ±π/2} per joint: the whole grid for legs, joint by joint for long chains.
  constexpr int N = Chain_::dof;
  const double values[3] = {0.0, pi_v<double> / 2, -pi_v<double> / 2};
  if (full_grid) {
    int count = 1;
    for (int k = 0; k < N; ++k) count *= 3;
    for (int c = 0; c < count; ++c) {
      Vec<double, N> q;
      for (int k = 0, r = c; k < N; ++k, r /= 3) q(k) = values[r % 3];
      worst = std::max(worst, fk_difference(model, data, kdl, solver, q));
    }
  } else {
    for (int k = 0; k < N; ++k)
      for (double v : values) {
        Vec<double, N> q = random_configuration(model, rng);
        q(k) = v;
        worst = std::max(worst, fk_difference(model, data, kdl, solver, q));
      }
  }
  INFO("largest difference to KDL over all frames: " << worst);
  CHECK(worst <= 1e-12);
}

}  // namespace

TEST_CASE("FK equals KDL: FUmanoid leg, both sides, random and full {0, ±π/2} grid") {
  check_against_kdl(fumanoid::leg_geometry<double>(fumanoid::Side::left), true);
  check_against_kdl(fumanoid::leg_geometry<double>(fumanoid::Side::right), true);
}

TEST_CASE("FK equals KDL: standard 6-DoF leg") { check_against_kdl(six_dof_leg_geometry(), true); }

TEST_CASE("FK equals KDL: 14-DoF synthetic chain with every joint kind") {
  for (unsigned seed : {1u, 2u, 3u}) check_against_kdl(synthetic_geometry(seed), false);
}

TEST_CASE_TEMPLATE("Parallelogram invariant: the sole's orientation ignores KNEE_TOP and KNEE_BOTTOM", S,
                   float, double) {
  const Model<FumanoidLeg, S> model(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  Data<FumanoidLeg, S> data;
  std::mt19937 rng(7);
  const double tol = std::is_same_v<S, double> ? 1e-12 : 1e-6;
  double worst = 0;
  for (int n = 0; n < 2000; ++n) {
    auto q = random_configuration(model, rng);
    const Mat3<S> R_ref = forward_kinematics(model, data, q).R;
    for (int m = 0; m < 5; ++m) {
      auto q2 = random_configuration(model, rng);
      q(fumanoid::KNEE_TOP) = q2(fumanoid::KNEE_TOP);
      q(fumanoid::KNEE_BOTTOM) = q2(fumanoid::KNEE_BOTTOM);
      const Mat3<S> R = forward_kinematics(model, data, q).R;
      worst = std::max(worst, static_cast<double>((R - R_ref).template lpNorm<Eigen::Infinity>()));
    }
  }
  INFO("largest change of the sole rotation: " << worst);
  CHECK(worst <= tol);
}

TEST_CASE_TEMPLATE("FK in float stays close to double", S, float) {
  const auto g = fumanoid::leg_geometry<double>(fumanoid::Side::right);
  const Model<FumanoidLeg, double> md(g);
  const Model<FumanoidLeg, S> mf(g);
  Data<FumanoidLeg, double> dd;
  Data<FumanoidLeg, S> df;
  std::mt19937 rng(11);
  double worst = 0;
  for (int n = 0; n < 10000; ++n) {
    const auto q = random_configuration(md, rng);
    const Vec3<double> pd = forward_kinematics(md, dd, q).p;
    const Vec3<double> pf = forward_kinematics(mf, df, q.template cast<S>()).p.template cast<double>();
    worst = std::max(worst, (pd - pf).norm());
  }
  INFO("float sole position error: " << worst << " m");
  CHECK(worst < 1e-6);
}
