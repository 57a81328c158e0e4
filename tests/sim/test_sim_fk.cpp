// The generated FUmanoid MJCF against the library: MuJoCo's forward
// kinematics of both legs (every chain frame and joint axis) equals legkit's
// FK for random in-limit configurations; masses and the whole-robot CoM agree;
// the model loads and steps at >= 500 Hz.
#include "fumanoid_poser.hpp"
#include "robots.hpp"

#include "legkit/chain/center_of_mass.hpp"
#include "legkit/chain/forward_kinematics.hpp"

#include <doctest/doctest.h>

#include <random>

using namespace legkit;
using legkit::sim::JointVector;

namespace {

constexpr std::array<const char*, fumanoid::LegChain::n_joints> entry_body{
    "hip_yaw_link", "hip_roll_link", "hip_pitch_link", "knee_top_link", "knee_link",
    "knee_bottom_link", "foot_pitch_link", "foot_roll_link", "sole_link"};

Eigen::Vector3d body_pos(const mjData* d, int b) { return Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b); }
Eigen::Matrix3d body_rot(const mjData* d, int b) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
}

/// Torso at the world origin, level: world frame = torso frame.
void place_torso_at_origin(sim::Simulation& s) {
  const int q0 = s.model()->jnt_qposadr[s.model()->body_jntadr[s.torso_body_id()]];
  double* q = s.data()->qpos + q0;
  q[0] = q[1] = q[2] = 0.0;
  q[3] = 1.0;
  q[4] = q[5] = q[6] = 0.0;
}

}  // namespace

TEST_CASE("MuJoCo FK of both FUmanoid legs equals legkit FK within 1e-9 m on 1000 random configurations") {
  const fumanoid::RobotGeometry<double> g{};
  sim::Simulation s(sim::fumanoid_description(g));
  const std::array<fumanoid::Side, 2> sides{fumanoid::Side::left, fumanoid::Side::right};
  const Model<fumanoid::LegChain, double> legs[2] = {Model<fumanoid::LegChain, double>(g.leg(sides[0])),
                                                     Model<fumanoid::LegChain, double>(g.leg(sides[1]))};
  Data<fumanoid::LegChain, double> data[2];
  std::array<std::array<int, fumanoid::LegChain::n_joints>, 2> body{};
  for (std::size_t f = 0; f < 2; ++f)
    for (std::size_t i = 0; i < body[f].size(); ++i) {
      body[f][i] = s.body(((f == 0 ? "l_" : "r_") + std::string(entry_body[i])).c_str());
      REQUIRE(body[f][i] >= 0);
    }
  std::mt19937 rng(20240611);
  double worst_p = 0.0, worst_R = 0.0, worst_axis = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    JointVector q = JointVector::Zero(s.dof());
    for (int k = 0; k < s.dof(); ++k)
      q(k) = std::uniform_real_distribution<double>(s.q_lower()(k), s.q_upper()(k))(rng);
    place_torso_at_origin(s);
    s.set_joint_positions(q);
    mj_kinematics(s.model(), s.data());
    for (std::size_t f = 0; f < 2; ++f) {
      const Vec<double, 7> ql = q.segment<7>(7 * static_cast<int>(f));
      CHECK(legs[f].within_limits(ql));
      forward_kinematics(legs[f], data[f], ql);
      for (std::size_t i = 0; i < body[f].size(); ++i) {
        worst_p = std::max(worst_p, (body_pos(s.data(), body[f][i]) - data[f].X_BaseBody[i].p).norm());
        worst_R = std::max(worst_R, (body_rot(s.data(), body[f][i]) - data[f].X_BaseBody[i].R).norm());
      }
      // Joint axes: MuJoCo's anchor and axis of each actuated hinge.
      for (int k = 0; k < 7; ++k) {
        const std::size_t i = fumanoid::LegChain::joint_of_dof[static_cast<std::size_t>(k)];
        const int j = mj_name2id(s.model(), mjOBJ_JOINT, s.description().joints[7 * f + k].c_str());
        const Eigen::Vector3d anchor = Eigen::Map<const Eigen::Vector3d>(s.data()->xanchor + 3 * j);
        const Eigen::Vector3d axis = Eigen::Map<const Eigen::Vector3d>(s.data()->xaxis + 3 * j);
        worst_p = std::max(worst_p, (anchor - data[f].p_axis[i]).norm());
        worst_axis = std::max(worst_axis, (axis - data[f].axis[i]).norm());
      }
    }
  }
  MESSAGE("worst position error " << worst_p << " m, rotation " << worst_R << ", axis " << worst_axis);
  CHECK(worst_p < 1e-9);
  CHECK(worst_R < 1e-9);
  CHECK(worst_axis < 1e-9);
}

TEST_CASE("the model's masses and whole-robot CoM are the library's") {
  const fumanoid::RobotGeometry<double> g{};
  sim::Simulation s(sim::fumanoid_description(g));
  CHECK(std::abs(s.model()->body_subtreemass[s.torso_body_id()] - fumanoid::total_mass(g)) < 1e-12);
  CHECK(std::abs(fumanoid::total_mass(g) - 4.8) < 1e-12);  // thesis §4.1
  sim::FumanoidPoser poser(g);
  std::mt19937 rng(7);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    JointVector q = JointVector::Zero(s.dof());
    for (int k = 0; k < 14; ++k)  // legs random, arms and head at 0 (the library's rigid upper body)
      q(k) = std::uniform_real_distribution<double>(s.q_lower()(k), s.q_upper()(k))(rng);
    q(20) = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);  // head yaw: axis through its CoM
    place_torso_at_origin(s);
    s.set_joint_positions(q);
    mj_kinematics(s.model(), s.data());
    mj_comPos(s.model(), s.data());
    const Eigen::Vector3d c_mj = Eigen::Map<const Eigen::Vector3d>(s.data()->subtree_com + 3 * s.torso_body_id());
    const Vec<double, 7> ql = q.segment<7>(0), qr = q.segment<7>(7);
    worst = std::max(worst, (c_mj - poser.com_torso(ql, qr)).norm());
  }
  CHECK(worst < 1e-9);
}

TEST_CASE("standing CoM about 0.35 m high (thesis §4.1), physics at >= 500 Hz, the model steps") {
  sim::Simulation s(sim::fumanoid_description());
  sim::FumanoidPoser poser;
  const JointVector q = poser.stance();
  s.reset(q);
  const double com_z = s.truth().p_World_com.z();
  MESSAGE("standing CoM height " << com_z << " m");
  CHECK(std::abs(com_z - 0.35) < 0.01);
  CHECK(1.0 / s.timestep() >= 500.0);
  for (int i = 0; i < 100; ++i) s.step();
  CHECK(std::isfinite(s.data()->qpos[2]));
  CHECK(s.time() == doctest::Approx(100 * s.timestep()));
}
