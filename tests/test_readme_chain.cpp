// The README's "defining a new chain" example, compiled and checked here so
// the README never shows code that does not work.
#include "legkit/chain/numeric_ik.hpp"

#include <doctest/doctest.h>

// ---- README example begins ----
using namespace legkit;
// A 3-DoF planar leg: hip pitch, knee pitch, ankle pitch, then the sole.
using Leg3 = Chain<Revolute<Axis::Y>, Revolute<Axis::Y>, Revolute<Axis::Y>, Fixed>;
constexpr ChainGeometry<Leg3, double> leg3_geometry() {
  ChainGeometry<Leg3, double> g{};
  g.joints[1].origin.z = -0.12;                  // thigh, m (assumed)
  g.joints[2].origin.z = -0.12;                  // shank, m (assumed)
  g.joints[3].origin.z = -0.03;                  // ankle to sole, m (assumed)
  g.joints[1].limits = {0.0, 2.4};               // the knee bends one way only
  g.joints[2].body = {0.2, {0.02, 0.0, -0.02}};  // foot: kg, CoM in its frame
  return g;
}
// ---- README example ends ----

TEST_CASE("README: a new chain in ten lines works with every algorithm") {
  const Model<Leg3, double> model(leg3_geometry());
  Data<Leg3, double> data;
  const Vec<double, 3> q(-0.3, 0.6, -0.3);
  const Pose<double>& X_HipSole = forward_kinematics(model, data, q);
  CHECK(X_HipSole.p.z() < -0.2);
  CHECK((X_HipSole.R - Mat3<double>::Identity()).norm() < 1e-12);  // pitches cancel
  Mat<double, 6, 3> J;
  jacobian(model, data, q, J);
  Mat<double, 3, 3> J_com;
  com_jacobian(model, data, q, J_com);
  CHECK(model.total_mass == doctest::Approx(0.2));
  PositionTask<double> task;
  task.p_target = X_HipSole.p + Vec3<double>(0.02, 0.0, 0.01);
  const auto r = solve_ik(model, data, q, IkOptions<double>{}, task);
  CHECK(r.ok());
}
