// Real time: FK, Jacobians, CoM, CoM Jacobian, numeric IK and the humanoid tree do not touch the
// heap (both witnesses of support/alloc_counter.hpp).
#include "support/alloc_counter.hpp"

#include "support/chains.hpp"

#include "legkit/chain/biped.hpp"
#include "legkit/chain/humanoid.hpp"
#include "legkit/chain/numeric_ik.hpp"
#include "legkit/ik/leg_ik.hpp"
#include "legkit/robots/op3.hpp"
#include "legkit/robots/unitree_g1.hpp"

#include <doctest/doctest.h>

using namespace legkit;
using namespace legkit::testing;

TEST_CASE_TEMPLATE("No heap allocation in FK, Jacobians, CoM, CoM Jacobian, numeric IK", S, float, double) {
  const Model<fumanoid::LegChain, S> model(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  const auto robot = fumanoid::make_robot<S>();
  Data<fumanoid::LegChain, S> data;
  BipedData<fumanoid::LegChain, S> bdata;
  std::mt19937 rng(5);
  std::array<Vec<S, 7>, 16> qs;
  for (auto& q : qs) q = random_configuration(model, rng);
  const auto q0 = fumanoid::nominal_stance<S>();
  Mat<S, 6, 7> J;
  Mat<S, 3, 7> Jc, Jl, Jr;
  PoseTask<S> pose;
  ComTask<S> com;
  IkOptions<S> options;
  S sink(0);
  // A target held by a limit: the restarts run, from ranked spread seeds, and the seed margin moves the seed.
  auto narrow = fumanoid::leg_geometry<double>(fumanoid::Side::left);
  narrow.joints[0].limits = {-0.1, 0.1};
  const Model<fumanoid::LegChain, S> held_model(narrow);
  auto q_held = fumanoid::nominal_stance<S>();
  q_held(fumanoid::HIP_YAW) = S(0.5);
  PoseTask<S> held;
  held.X_target = forward_kinematics(held_model, data, q_held);
  IkOptions<S> held_options;
  held_options.seed_margin = S(0.2);

  const auto seen = count_allocations([&] {
      for (const auto& q : qs) {
        sink += forward_kinematics(model, data, q).p.sum();
        jacobian(model, data, q, J);
        sink += J.sum();
        sink += com_jacobian(model, data, q, Jc).sum();
        pose.X_target = data.X_BaseTip();
        com.p_target = data.p_com;
        const auto r = solve_ik(model, data, q0, options, pose);
        const auto r2 = solve_ik(model, data, q0, options, pose, com);
        sink += r.q.sum() + r2.q.sum();
        const auto r3 = solve_ik(held_model, data, q0, held_options, held);
        REQUIRE(r3.status == IkStatus::joint_limit);
        sink += r3.q.sum();
        sink += center_of_mass(robot, bdata, q, q0).sum();
        com_jacobian(robot, bdata, Jl, Jr);
        sink += Jl.sum() + Jr.sum();
      }
  });
  INFO("operator new calls " << seen.new_calls << ", Eigen heap allocations " << seen.eigen_mallocs);
  CHECK(seen.none());
  CHECK(std::isfinite(static_cast<double>(sink)));
}

TEST_CASE_TEMPLATE("No heap allocation in the generated LegIk (exact, Newton, LM fallback, FUmanoid, refusals)", S, float,
                   double) {
  using Leg = Chain<Revolute<Axis::Y>, Revolute<Axis::X, -1>, Revolute<Axis::Z>, Revolute<Axis::Y>, Revolute<Axis::Y>,
                    Revolute<Axis::X>, Fixed>;
  std::mt19937 rng(21);
  const auto g = random_leg<Leg>(rng, true);
  LegIk<Leg, S> offset_ik(g);
  LegIk<SixDofLeg, S> exact_ik(six_dof_leg_geometry());
  LegIk<unitree_g1::LegChain, S> g1_ik(unitree_g1::leg_geometry<double>(Side::left));
  LegIk<fumanoid::LegChain, S> fu_ik(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  const Model<Leg, S> m_off(g);
  const Model<SixDofLeg, S> m_exact(six_dof_leg_geometry());
  const Model<unitree_g1::LegChain, S> m_g1(unitree_g1::leg_geometry<double>(Side::left));
  Data<Leg, S> d_off;
  Data<SixDofLeg, S> d_exact;
  Data<unitree_g1::LegChain, S> d_g1;
  std::array<Pose<S>, 16> t_off, t_exact, t_g1;
  for (std::size_t i = 0; i < 16; ++i) {
    t_off[i] = forward_kinematics(m_off, d_off, random_configuration(m_off, rng));
    t_exact[i] = forward_kinematics(m_exact, d_exact, random_configuration(m_exact, rng));
    t_g1[i] = forward_kinematics(m_g1, d_g1, random_configuration(m_g1, rng));
  }
  Pose<S> far;
  far.p = Vec3<S>(S(3), S(0), S(0));  // unreachable: every fallback runs
  Pose<S> bad = t_off[0];
  bad.R *= S(2);
  S sink(0);
  const auto seen = count_allocations([&] {
    for (std::size_t i = 0; i < 16; ++i) {
      sink += offset_ik.solve(t_off[i]).q.sum() + exact_ik.solve(t_exact[i]).q.sum() + g1_ik.solve(t_g1[i]).q.sum();
      sink += fu_ik.solve(Vec3<S>(S(0.01), S(0.05), S(-0.3)), S(0.1)).q.sum();
    }
    sink += offset_ik.solve(far, LegIkMode::nearest).q.sum() + offset_ik.solve(bad).q.sum();
    sink += exact_ik.solve(far, LegIkMode::nearest).q.sum();
  });
  INFO("operator new calls " << seen.new_calls << ", Eigen heap allocations " << seen.eigen_mallocs);
  CHECK(seen.none());
  CHECK(std::isfinite(static_cast<double>(sink)));
}

// The humanoid tree (chain/humanoid.hpp) on the three robots, the G1 with its waist.
namespace {

/// Every per-frame humanoid call on 16 configurations.
template <class C, class S> Allocations allocations(const Humanoid<C, S>& robot, S& sink) {
  using H = Humanoid<C, S>;
  HumanoidData<C, S> data;
  std::mt19937 rng(3);
  std::array<typename H::Configuration, 16> qs;
  for (auto& q : qs)
    for (int k = 0; k < H::dof; ++k)
      q(k) = S(std::uniform_real_distribution<double>(double(robot.q_lower(k)), double(robot.q_upper(k)))(rng));
  Mat<S, 3, H::dof> J;
  return count_allocations([&] {
      for (const auto& q : qs) {
        forward_kinematics(robot, data, q);
        sink += center_of_mass(robot, data).sum();
        com_jacobian(robot, data, J);
        sink += J.sum();
        sink += com_jacobian(robot, data, q, J).sum();
        sink += X_TorsoSole(data, Side::left).p.sum() + X_PelvisSole(data, Side::right).p.sum();
        sink += leg_target_in_pelvis(data, X_TorsoSole(data, Side::right)).p.sum() + p_TorsoCom(data).sum();
        sink += robot.clamp(q).sum();
      }
  });
}

}  // namespace

TEST_CASE_TEMPLATE("No heap allocation in the humanoid FK, CoM, CoM Jacobian and frame helpers", S, float, double) {
  const auto fumanoid = fumanoid::make_humanoid<S>();
  const auto op3 = op3::make_humanoid<S>();
  const auto g1 = unitree_g1::make_humanoid<S>();
  S sink(0);
  CHECK(allocations(fumanoid, sink).none());
  CHECK(allocations(op3, sink).none());
  CHECK(allocations(g1, sink).none());
  CHECK(std::isfinite(static_cast<double>(sink)));
}
