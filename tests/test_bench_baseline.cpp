// The benchmarks' hand-written baselines (bench/handwritten_*.hpp) compute what
// legkit computes: tip pose, 6×N Jacobian, CoM and 3×N CoM Jacobian on seeded
// random configurations, for the default numbers and for seeded random
// calibrations of the same legs (the numbers are run-time values), in float
// and double. structure() refuses a leg the code was not written for.
#include "support/chains.hpp"

#include "../bench/handwritten_fumanoid.hpp"
#include "../bench/handwritten_op3.hpp"

#include "legkit/chain/center_of_mass.hpp"
#include "legkit/chain/jacobian.hpp"

#include <doctest/doctest.h>

using namespace legkit;
using namespace legkit::testing;

namespace {

template <class S> struct Tol;
template <> struct Tol<double> { static constexpr double v = 1e-12; };
template <> struct Tol<float> { static constexpr double v = 1e-5; };

template <class A, class B> double diff(const A& a, const B& b) {
  return (a.template cast<double>() - b.template cast<double>()).cwiseAbs().maxCoeff();
}

/// Runs baseline and legkit side by side on random q; the largest difference.
template <class Chain_, class S, class Baseline> double worst_difference(const Model<Chain_, S>& model, unsigned seed) {
  constexpr int N = Chain_::dof;
  Baseline hand(model);
  REQUIRE(hand.structure());
  Data<Chain_, S> data;
  std::mt19937 rng(seed);
  double worst = 0;
  for (int n = 0; n < 500; ++n) {
    const auto q = random_configuration(model, rng);
    Mat<S, 6, N> J, J_hand;
    Mat<S, 3, N> Jc, Jc_hand;
    const Pose<S> X_hand = hand.fk(q);
    const Pose<S> X = forward_kinematics(model, data, q);
    worst = std::max({worst, diff(X.p, X_hand.p), diff(X.R, X_hand.R)});
    const Pose<S> X_jac = hand.jacobian(q, J_hand);
    jacobian(model, data, q, J);
    worst = std::max({worst, diff(J, J_hand), diff(X.p, X_jac.p), diff(X.R, X_jac.R)});
    const Vec3<S> c_hand = hand.com(q);
    const Vec3<S> c = center_of_mass(model, data, q);
    const Vec3<S> c_jac_hand = hand.com_jacobian(q, Jc_hand);
    com_jacobian(model, data, q, Jc);
    worst = std::max({worst, diff(c, c_hand), diff(c, c_jac_hand), diff(Jc, Jc_hand)});
  }
  return worst;
}

std::uniform_real_distribution<double> around(double v) {
  return std::uniform_real_distribution<double>(std::min(0.8 * v, 1.2 * v), std::max(0.8 * v, 1.2 * v));
}

/// A seeded random calibration of the FUmanoid leg: every length and mass
/// moved by up to ±20 %, every CoM by up to ±2 cm per axis.
fumanoid::RobotGeometry<double> random_fumanoid(std::mt19937& rng) {
  fumanoid::RobotGeometry<double> g{};
  auto& d = g.dimensions;
  for (double* v : {&d.hip_offset_y, &d.hip_yaw_to_roll, &d.thigh, &d.knee, &d.shank, &d.ankle_to_sole}) *v = around(*v)(rng);
  std::uniform_real_distribution<double> offset(-0.02, 0.02);
  auto& m = g.leg_masses;
  for (Inertial<double>* b : {&m.hip_yaw, &m.hip_roll, &m.hip_pitch, &m.thigh_bars, &m.knee_piece, &m.shank_bars, &m.ankle,
                              &m.foot_pitch, &m.foot}) {
    b->mass = around(b->mass)(rng);
    for (double& c : b->com) c += offset(rng);
  }
  return g;
}

ChainGeometry<op3::LegChain, double> random_op3(std::mt19937& rng) {
  op3::LegDimensions<double> d{};
  for (double* v : {&d.hip_offset_y, &d.hip_yaw_to_roll, &d.roll_to_pitch_x, &d.roll_frame_x, &d.pitch_axis_y, &d.thigh,
                    &d.shank, &d.ankle_roll_to_axes_x, &d.ankle_to_sole})
    *v = around(*v)(rng);
  auto g = op3::leg_geometry<double>(Side::left, {}, d);
  std::uniform_real_distribution<double> offset(-0.02, 0.02);
  g.base = {around(1.0)(rng), {offset(rng), offset(rng), offset(rng)}};
  for (auto& j : g.joints) {
    if (j.body.mass == 0.0) continue;  // the sole stays massless, as on the robot
    j.body.mass = around(j.body.mass)(rng);
    for (double& c : j.body.com) c += offset(rng);
  }
  return g;
}

}  // namespace

TEST_CASE_TEMPLATE("hand-written FUmanoid leg equals legkit: both sides, default and random calibrations", S, float, double) {
  using Hand = bench::HandwrittenFumanoidLeg<S>;
  double worst = 0;
  worst = std::max(worst, worst_difference<fumanoid::LegChain, S, Hand>(
                              Model<fumanoid::LegChain, S>(fumanoid::leg_geometry<double>(Side::left)), 1));
  worst = std::max(worst, worst_difference<fumanoid::LegChain, S, Hand>(
                              Model<fumanoid::LegChain, S>(fumanoid::leg_geometry<double>(Side::right)), 2));
  std::mt19937 rng(3);
  for (int n = 0; n < 5; ++n) {
    const auto g = random_fumanoid(rng);
    for (const Side side : {Side::left, Side::right})
      worst = std::max(worst, worst_difference<fumanoid::LegChain, S, Hand>(Model<fumanoid::LegChain, S>(g.leg(side)),
                                                                            unsigned(10 + n)));
  }
  INFO("largest difference " << worst);
  CHECK(worst <= Tol<S>::v);
}

TEST_CASE_TEMPLATE("hand-written OP3 left leg equals legkit: default and random calibrations", S, float, double) {
  using Hand = bench::HandwrittenOp3Leg<S>;
  double worst = worst_difference<op3::LegChain, S, Hand>(Model<op3::LegChain, S>(op3::leg_geometry<double>(Side::left)), 4);
  std::mt19937 rng(5);
  for (int n = 0; n < 5; ++n)
    worst = std::max(worst, worst_difference<op3::LegChain, S, Hand>(Model<op3::LegChain, S>(random_op3(rng)), unsigned(20 + n)));
  INFO("largest difference " << worst);
  CHECK(worst <= Tol<S>::v);
}

TEST_CASE_TEMPLATE("hand-written baselines refuse legs they were not written for", S, float, double) {
  // The OP3's right leg turns its pitch frames by π: not the left leg's structure.
  CHECK_FALSE(bench::HandwrittenOp3Leg<S>(Model<op3::LegChain, S>(op3::leg_geometry<double>(Side::right))).structure());
  auto g = fumanoid::leg_geometry<double>(Side::left);
  g.joints[4].origin.x = 0.01;  // a knee piece off its design axis
  CHECK_FALSE(bench::HandwrittenFumanoidLeg<S>(Model<fumanoid::LegChain, S>(g)).structure());
  g = fumanoid::leg_geometry<double>(Side::left);
  g.joints[6].origin.roll = 0.1;  // a rotated placement
  CHECK_FALSE(bench::HandwrittenFumanoidLeg<S>(Model<fumanoid::LegChain, S>(g)).structure());
}
