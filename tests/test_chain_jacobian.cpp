// The analytic Jacobians (thesis §5.2 parallelogram rule; CoM by augmented
// bodies) against central finite differences, an autodiff scalar and KDL,
// on three chains, in float and double.
#include "support/chains.hpp"
#include "support/derivatives.hpp"
#include "support/kdl_bridge.hpp"

#include "legkit/chain/biped.hpp"
#include "legkit/chain/jacobian.hpp"

#include <doctest/doctest.h>
#include <kdl/chainjnttojacsolver.hpp>

using namespace legkit;
using namespace legkit::testing;

namespace {

template <class S> struct Tol;
template <> struct Tol<double> { static constexpr double fd = 1e-6, h = 1e-6; };
template <> struct Tol<float> { static constexpr double fd = 2e-3, h = 2e-3; };

template <class A, class B> double rel_diff(const A& a, const B& b) {
  return (a - b).norm() / std::max(1e-9, static_cast<double>(b.norm()));
}

template <class Chain_, class S>
void check_finite_differences(const ChainGeometry<Chain_, double>& g, int samples) {
  const Model<Chain_, S> model(g);
  Data<Chain_, S> data;
  std::mt19937 rng(42);
  double worst_tip = 0, worst_com = 0;
  for (int n = 0; n < samples; ++n) {
    const auto q = random_configuration(model, rng);
    Mat<S, 6, Chain_::dof> J;
    Mat<S, 3, Chain_::dof> Jc;
    jacobian(model, data, q, J);
    com_jacobian(model, data, q, Jc);
    const S h = S(Tol<S>::h);
    worst_tip = std::max(worst_tip, rel_diff(J.template cast<double>(), fd_tip_jacobian(model, q, h).template cast<double>()));
    worst_com = std::max(worst_com, rel_diff(Jc.template cast<double>(), fd_com_jacobian(model, q, h).template cast<double>()));
  }
  INFO("relative difference to central differences: tip " << worst_tip << ", CoM " << worst_com);
  CHECK(worst_tip <= Tol<S>::fd);
  CHECK(worst_com <= Tol<S>::fd);
}

template <class Chain_> void check_autodiff_and_kdl(const ChainGeometry<Chain_, double>& g) {
  constexpr int N = Chain_::dof;
  const Model<Chain_, double> model(g);
  Data<Chain_, double> data;
  AutodiffReference<Chain_> ad(g);
  const KdlChain kdl = make_kdl_chain(model);
  KDL::ChainJntToJacSolver jac_solver(kdl.chain);
  KDL::Jacobian Jk(kdl.chain.getNrOfJoints());
  std::mt19937 rng(43);
  double worst_ad = 0, worst_ad_com = 0, worst_kdl = 0;
  for (int n = 0; n < 10000; ++n) {
    const auto q = random_configuration(model, rng);
    Mat<double, 6, N> J, J_ad;
    Mat<double, 3, N> Jc, Jc_ad;
    jacobian(model, data, q, J);
    com_jacobian(model, data, q, Jc);
    ad.evaluate(q, J_ad, Jc_ad);
    jac_solver.JntToJac(kdl.expand(q), Jk);
    worst_ad = std::max(worst_ad, (J - J_ad).template lpNorm<Eigen::Infinity>());
    worst_ad_com = std::max(worst_ad_com, (Jc - Jc_ad).template lpNorm<Eigen::Infinity>());
    worst_kdl = std::max(worst_kdl, (J - kdl.contract<N>(Jk)).template lpNorm<Eigen::Infinity>());
  }
  INFO("autodiff: tip " << worst_ad << ", CoM " << worst_ad_com << "; KDL: " << worst_kdl);
  CHECK(worst_ad <= 1e-12);
  CHECK(worst_ad_com <= 1e-12);
  CHECK(worst_kdl <= 1e-12);
}

}  // namespace

TEST_CASE_TEMPLATE("Jacobians equal central differences: FUmanoid leg", S, float, double) {
  check_finite_differences<FumanoidLeg, S>(fumanoid::leg_geometry<double>(fumanoid::Side::left), 10000);
  check_finite_differences<FumanoidLeg, S>(fumanoid::leg_geometry<double>(fumanoid::Side::right), 2000);
}

TEST_CASE_TEMPLATE("Jacobians equal central differences: 6-DoF leg and synthetic chain", S, float, double) {
  check_finite_differences<SixDofLeg, S>(six_dof_leg_geometry(), 10000);
  check_finite_differences<SyntheticChain, S>(synthetic_geometry(5), 10000);
}

TEST_CASE("Jacobians equal autodiff (1e-12) and KDL's ChainJntToJacSolver") {
  check_autodiff_and_kdl(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  check_autodiff_and_kdl(six_dof_leg_geometry());
  check_autodiff_and_kdl(synthetic_geometry(6));
}

TEST_CASE("The parallelogram rule: a KNEE column has no angular part") {
  const Model<FumanoidLeg, double> model(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  Data<FumanoidLeg, double> data;
  std::mt19937 rng(3);
  for (int n = 0; n < 100; ++n) {
    Mat<double, 6, 7> J;
    jacobian(model, data, random_configuration(model, rng), J);
    CHECK(J.col(fumanoid::KNEE_TOP).tail<3>().norm() == 0.0);
    CHECK(J.col(fumanoid::KNEE_BOTTOM).tail<3>().norm() == 0.0);
    CHECK(J.col(fumanoid::KNEE_TOP).head<3>().norm() > 0.0);
  }
}

TEST_CASE_TEMPLATE("Whole-robot CoM Jacobian equals central differences", S, float, double) {
  const auto robot = fumanoid::make_robot<S>();
  BipedData<FumanoidLeg, S> data;
  std::mt19937 rng(44);
  const S h = S(Tol<S>::h);
  double worst = 0;
  for (int n = 0; n < 2000; ++n) {
    const auto ql = random_configuration(robot.left, rng);
    const auto qr = random_configuration(robot.right, rng);
    Mat<S, 3, 7> Jl, Jr, Jl_fd, Jr_fd;
    center_of_mass(robot, data, ql, qr);
    com_jacobian(robot, data, Jl, Jr);
    for (int k = 0; k < 7; ++k) {
      Vec<S, 7> p = ql, m = ql;
      p(k) += h;
      m(k) -= h;
      const Vec3<S> cp = center_of_mass(robot, data, p, qr), cm = center_of_mass(robot, data, m, qr);
      Jl_fd.col(k) = (cp - cm) / (S(2) * h);
      p = qr;
      m = qr;
      p(k) += h;
      m(k) -= h;
      const Vec3<S> dp = center_of_mass(robot, data, ql, p), dm = center_of_mass(robot, data, ql, m);
      Jr_fd.col(k) = (dp - dm) / (S(2) * h);
    }
    worst = std::max({worst, rel_diff(Jl.template cast<double>(), Jl_fd.template cast<double>()),
                      rel_diff(Jr.template cast<double>(), Jr_fd.template cast<double>())});
  }
  INFO("relative difference: " << worst);
  CHECK(worst <= Tol<S>::fd);
}
