// Masses and CoM of the chains and of the default FUmanoid (thesis §4.1:
// 4.8 kg, CoM about 0.35 m above the ground, a forward step of about 10 cm).
#include "support/chains.hpp"

#include "legkit/chain/biped.hpp"
#include "legkit/chain/numeric_ik.hpp"

#include <doctest/doctest.h>

using namespace legkit;
using namespace legkit::testing;

TEST_CASE("Total mass is the exact sum of the bodies (bars of parallelograms only)") {
  const auto g = synthetic_geometry(9);
  double sum = g.base.mass;
  for (std::size_t i = 0; i < SyntheticChain::n_joints; ++i) {
    sum += g.joints[i].body.mass;
    if (SyntheticChain::kinds[i] == JointKind::parallelogram) sum += g.joints[i].bar_body.mass;
  }
  const Model<SyntheticChain, double> model(g);
  CHECK(model.total_mass == doctest::Approx(sum).epsilon(1e-15));
  // CoM equals the mass-weighted mean of the bodies computed independently by FK of each body frame.
  Data<SyntheticChain, double> data;
  std::mt19937 rng(1);
  const auto q = random_configuration(model, rng);
  const Vec3<double> c = center_of_mass(model, data, q);
  Vec3<double> moment = g.base.mass * Vec3<double>(g.base.com[0], g.base.com[1], g.base.com[2]);
  for (std::size_t i = 0; i < SyntheticChain::n_joints; ++i)
    moment += g.joints[i].body.mass * (data.X_BaseBody[i] * Vec3<double>(g.joints[i].body.com[0], g.joints[i].body.com[1], g.joints[i].body.com[2]));
  // (the bars' contribution is checked by the CoM Jacobian tests; add it here from p_com_bar)
  for (std::size_t i = 0; i < SyntheticChain::n_joints; ++i)
    if (SyntheticChain::kinds[i] == JointKind::parallelogram) moment += g.joints[i].bar_body.mass * data.p_com_bar[i];
  CHECK((c - moment / sum).norm() < 1e-14);
}

TEST_CASE("A massless chain has its CoM at the base origin and a zero CoM Jacobian") {
  ChainGeometry<SixDofLeg, double> g = six_dof_leg_geometry();
  g.base.mass = 0;
  for (auto& j : g.joints) j.body.mass = 0;
  const Model<SixDofLeg, double> model(g);
  Data<SixDofLeg, double> data;
  Mat<double, 3, 6> J;
  const Vec3<double> c = com_jacobian(model, data, Vec<double, 6>::Constant(0.3), J);
  CHECK(c.norm() == 0.0);
  CHECK(J.norm() == 0.0);
}

TEST_CASE_TEMPLATE("The default FUmanoid: 4.8 kg, CoM about 0.35 m, mirrored legs", S, float, double) {
  const auto robot = fumanoid::make_robot<S>();
  const double tol = std::is_same_v<S, double> ? 1e-12 : 1e-5;
  CHECK(static_cast<double>(robot.total_mass) == doctest::Approx(4.8).epsilon(tol));
  CHECK(fumanoid::total_mass<double>() == doctest::Approx(4.8).epsilon(1e-12));
  BipedData<fumanoid::LegChain, S> data;
  const auto q = fumanoid::nominal_stance<S>();
  const Vec3<S> c = center_of_mass(robot, data, q, q);
  const double height = static_cast<double>(c.z() + fumanoid::stance_height<S>());
  INFO("standing CoM " << c.transpose() << ", height above the soles " << height);
  CHECK(height > 0.33);
  CHECK(height < 0.37);
  CHECK(std::abs(static_cast<double>(c.y())) < tol);  // mirror symmetry
  CHECK(std::abs(static_cast<double>(c.x())) < 0.005);  // over the feet
  // Both soles level, on one plane, under the hips.
  const Pose<S>& Xl = data.left.X_BaseTip();
  const Pose<S>& Xr = data.right.X_BaseTip();
  CHECK((Xl.R - Mat3<S>::Identity()).norm() < tol);
  CHECK(static_cast<double>(std::abs(Xl.p.z() + fumanoid::stance_height<S>())) < tol);
  CHECK(static_cast<double>(std::abs(Xl.p.z() - Xr.p.z())) < tol);
  CHECK(static_cast<double>(std::abs(Xl.p.y() + Xr.p.y())) < tol);
}

TEST_CASE("The default FUmanoid reaches a 10 cm forward step from its stance height") {
  // Front foot 5 cm ahead, back foot 5 cm behind the hip, soles level at stance height.
  const Model<fumanoid::LegChain, double> leg(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  Data<fumanoid::LegChain, double> data;
  const auto q0 = fumanoid::nominal_stance<double>();
  const Pose<double> X0 = forward_kinematics(leg, data, q0);
  IkOptions<double> options;
  options.max_iterations = 200;
  for (double dx : {0.05, -0.05}) {
    PoseTask<double> task;
    task.X_target = X0;
    task.X_target.p.x() += dx;
    const auto r = solve_ik(leg, data, q0, options, task);
    INFO("dx " << dx << ": " << to_string(r.status) << ", error " << r.position_error);
    CHECK(r.ok());
  }
}

TEST_CASE("The default FUmanoid joint limits lie inside the servos' 300° (thesis §4.1)") {
  const double half_range = 150.0 * pi_v<double> / 180.0;
  for (const auto side : {fumanoid::Side::left, fumanoid::Side::right}) {
    const Model<fumanoid::LegChain, double> leg(fumanoid::leg_geometry<double>(side));
    for (int k = 0; k < fumanoid::LEG_DOF; ++k) {
      CHECK(leg.q_lower(k) < leg.q_upper(k));
      CHECK(leg.q_lower(k) > -half_range);
      CHECK(leg.q_upper(k) < half_range);
      // The nominal stance is inside the limits, with room to move.
      CHECK(fumanoid::nominal_stance<double>()(k) > leg.q_lower(k));
      CHECK(fumanoid::nominal_stance<double>()(k) < leg.q_upper(k));
    }
  }
}
