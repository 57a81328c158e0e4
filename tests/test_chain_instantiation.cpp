// Every class template of the chain layer explicitly instantiated for float
// and double, so members no test calls still compile (as manif/Sophus do).
#include "support/chains.hpp"

#include "legkit/chain/biped.hpp"
#include "legkit/chain/numeric_ik.hpp"

#include <doctest/doctest.h>

template struct legkit::Pose<float>;
template struct legkit::Pose<double>;
template class legkit::Model<legkit::fumanoid::LegChain, float>;
template class legkit::Model<legkit::fumanoid::LegChain, double>;
template class legkit::Model<legkit::testing::SyntheticChain, float>;
template class legkit::Model<legkit::testing::SyntheticChain, double>;
template struct legkit::Data<legkit::fumanoid::LegChain, float>;
template struct legkit::Data<legkit::fumanoid::LegChain, double>;
template struct legkit::Biped<legkit::fumanoid::LegChain, float>;
template struct legkit::Biped<legkit::fumanoid::LegChain, double>;
template struct legkit::BipedData<legkit::fumanoid::LegChain, float>;
template struct legkit::BipedData<legkit::fumanoid::LegChain, double>;
template struct legkit::PoseTask<float>;
template struct legkit::PoseTask<double>;
template struct legkit::PositionTask<float>;
template struct legkit::PositionTask<double>;
template struct legkit::ComTask<float>;
template struct legkit::ComTask<double>;
template struct legkit::IkOptions<float>;
template struct legkit::IkOptions<double>;
template struct legkit::IkResult<float, 7>;
template struct legkit::IkResult<double, 7>;
template struct legkit::ChainGeometry<legkit::fumanoid::LegChain, float>;
template struct legkit::JointGeometry<double>;
template struct legkit::fumanoid::RobotGeometry<float>;
template struct legkit::fumanoid::RobotGeometry<double>;
template struct legkit::fumanoid::LegDimensions<float>;
template struct legkit::fumanoid::LegMasses<float>;
template struct legkit::fumanoid::LegLimits<float>;
template struct legkit::fumanoid::UpperBody<float>;
template struct legkit::JointGeometry<float>;
template struct legkit::ChainGeometry<legkit::fumanoid::LegChain, double>;
template struct legkit::Origin<float>;
template struct legkit::Origin<double>;
template struct legkit::DhRow<float>;
template struct legkit::DhRow<double>;
template struct legkit::Limits<float>;
template struct legkit::Limits<double>;
template struct legkit::Inertial<float>;
template struct legkit::Inertial<double>;
template struct legkit::TaskError<float>;
template struct legkit::TaskError<double>;
template struct legkit::detail::JointModel<float>;
template struct legkit::detail::JointModel<double>;
template struct legkit::Revolute<legkit::Axis::X, -1>;
template struct legkit::Prismatic<legkit::Axis::Z, 1>;
template struct legkit::Parallelogram<legkit::Axis::Y, -1>;
template struct legkit::Chain<legkit::Revolute<legkit::Axis::Z>, legkit::Fixed>;

using namespace legkit;

TEST_CASE("Chain types: DoF counts and indices are compile-time constants") {
  static_assert(fumanoid::LegChain::dof == 7);
  static_assert(fumanoid::LegChain::n_joints == 9);
  static_assert(fumanoid::LegChain::dof_index[4] == -1);  // the knee piece
  static_assert(fumanoid::LegChain::dof_index[5] == fumanoid::KNEE_BOTTOM);
  static_assert(fumanoid::LegChain::joint_of_dof[fumanoid::FOOT_ROLL] == 7);
  static_assert(testing::SyntheticChain::dof == 14);
  static_assert(testing::RevoluteChain<48>::dof == 48);
  static_assert(Mat<double, 6, fumanoid::LegChain::dof>::ColsAtCompileTime == 7);
  // The geometry is a constexpr value.
  constexpr auto g = fumanoid::leg_geometry<double>(fumanoid::Side::right);
  static_assert(g.joints[0].origin.y < 0.0);
  static_assert(fumanoid::total_mass<double>() > 4.79 && fumanoid::total_mass<double>() < 4.81);
  CHECK(g.joints[3].bar[2] == doctest::Approx(-0.12));
}

TEST_CASE("PositionTask alone: the sole's origin, any orientation") {
  const Model<fumanoid::LegChain, double> model(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  Data<fumanoid::LegChain, double> data;
  PositionTask<double> task;
  task.p_target = forward_kinematics(model, data, fumanoid::nominal_stance<double>()).p + Vec3<double>(0.03, 0.02, 0.01);
  const auto r = solve_ik(model, data, fumanoid::nominal_stance<double>(), IkOptions<double>{}, task);
  CHECK(r.ok());
  CHECK((data.X_BaseTip().p - task.p_target).norm() < 1e-6);
}

TEST_CASE("Every per-frame algorithm of the chain layer is noexcept") {
  const Model<fumanoid::LegChain, double> model(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  const auto robot = fumanoid::make_robot<double>();
  Data<fumanoid::LegChain, double> data;
  BipedData<fumanoid::LegChain, double> bdata;
  const Vec<double, 7> q = fumanoid::nominal_stance<double>();
  Mat<double, 6, 7> J;
  Mat<double, 3, 7> Jc, Jr;
  const PoseTask<double> pose{};
  const ComTask<double> com{};
  static_assert(noexcept(forward_kinematics(model, data, q)));
  static_assert(noexcept(jacobian(model, data, q, J)));
  static_assert(noexcept(tip_jacobian(data, J)));
  static_assert(noexcept(center_of_mass(model, data, q)));
  static_assert(noexcept(com_jacobian(model, data, q, Jc)));
  static_assert(noexcept(solve_ik(model, data, q, IkOptions<double>{}, pose, com)));
  static_assert(noexcept(center_of_mass(robot, bdata, q, q)));
  static_assert(noexcept(com_jacobian(robot, bdata, Jc, Jr)));
  static_assert(noexcept(model.clamp(q)));
  CHECK(model.within_limits(q));
}
