// The second robot in the same harness: the ROBOTIS OP3 (MuJoCo Menagerie
// model, shipped in examples/mujoco/models). MuJoCo's FK of both legs equals
// legkit's OP3 FK (legkit/robots/op3.hpp) within 1e-9 m on random
// configurations; on the stance from the library's OP3 IK it stands 10 s.
#include "harness.hpp"
#include "robots.hpp"
#include "support.hpp"

#include "legkit/robots/op3.hpp"

#include <doctest/doctest.h>

#include <random>

using namespace legkit;
using legkit::sim::JointVector;

namespace {

constexpr std::array<const char*, 6> op3_body{"hip_yaw_link", "hip_roll_link", "hip_pitch_link",
                                               "knee_link", "ank_pitch_link", "ank_roll_link"};

void place_torso_at_origin(sim::Simulation& s) {
  double* q = s.data()->qpos + s.model()->jnt_qposadr[s.model()->body_jntadr[s.torso_body_id()]];
  q[0] = q[1] = q[2] = 0.0;
  q[3] = 1.0;
  q[4] = q[5] = q[6] = 0.0;
}

}  // namespace

TEST_CASE("MuJoCo FK of both OP3 legs equals legkit's OP3 FK within 1e-9 m on 1000 random configurations") {
  sim::Simulation s(sim::op3_description());
  const op3::LegLimits<double> limits{};
  const std::array<op3::Side, 2> sides{op3::Side::left, op3::Side::right};
  const Model<op3::LegChain, double> legs[2] = {Model<op3::LegChain, double>(op3::leg_geometry<double>(sides[0], limits)),
                                                Model<op3::LegChain, double>(op3::leg_geometry<double>(sides[1], limits))};
  Data<op3::LegChain, double> data[2];
  std::array<std::array<int, 6>, 2> body{};
  for (std::size_t f = 0; f < 2; ++f)
    for (std::size_t i = 0; i < 6; ++i) {
      body[f][i] = s.body(((f == 0 ? "l_" : "r_") + std::string(op3_body[i])).c_str());
      REQUIRE(body[f][i] >= 0);
    }
  const Eigen::Matrix3d Rz_pi = rot_z(pi_v<double>);
  std::mt19937 rng(31337);
  double worst_p = 0.0, worst_R = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    JointVector q = JointVector::Zero(s.dof());
    for (std::size_t f = 0; f < 2; ++f)
      for (int k = 0; k < 6; ++k)
        q(6 * static_cast<int>(f) + k) =
            std::uniform_real_distribution<double>(legs[f].q_lower(k), legs[f].q_upper(k))(rng);
    place_torso_at_origin(s);
    s.set_joint_positions(q);
    mj_kinematics(s.model(), s.data());
    for (std::size_t f = 0; f < 2; ++f) {
      forward_kinematics(legs[f], data[f], q.segment<6>(6 * static_cast<int>(f)));
      for (std::size_t i = 0; i < 6; ++i) {
        const int b = body[f][i];
        const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(s.data()->xpos + 3 * b);
        const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s.data()->xmat + 9 * b);
        // op3.hpp: the right leg's hip pitch .. ankle pitch frames are the model's turned by π about z.
        const bool turned = f == 1 && i >= op3::HIP_PITCH && i <= op3::ANK_PITCH;
        worst_p = std::max(worst_p, (p - data[f].X_BaseBody[i].p).norm());
        worst_R = std::max(worst_R, (R - data[f].X_BaseBody[i].R * (turned ? Rz_pi : Eigen::Matrix3d::Identity())).norm());
      }
      // The sole point, in the ankle-roll frame as the harness has it.
      const int foot = body[f][5];
      const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s.data()->xmat + 9 * foot);
      const Eigen::Vector3d p_sole = Eigen::Map<const Eigen::Vector3d>(s.data()->xpos + 3 * foot) +
                                     R * s.description().p_Foot_sole[f];
      worst_p = std::max(worst_p, (p_sole - data[f].X_BaseTip().p).norm());
    }
  }
  MESSAGE("OP3 FK: worst position error " << worst_p << " m, rotation " << worst_R);
  CHECK(worst_p < 1e-9);
  CHECK(worst_R < 1e-9);
  // Masses: the library's OP3 weighs what the model does.
  const auto robot = op3::make_robot<double>();
  CHECK(std::abs(s.model()->body_subtreemass[s.torso_body_id()] - robot.total_mass) < 1e-9);
}

TEST_CASE("the OP3 stands 10 s in the same harness on the stance from the library's OP3 IK") {
  sim::Simulation s(sim::op3_description());
  const op3::LegDimensions<double> d{};
  op3::LegIk<double> ik_l(op3::Side::left), ik_r(op3::Side::right);
  // Stance: knees bent, soles level 2.5 cm higher than with straight legs, the
  // torso shifted so the CoM lies over the middle of the feet (fixed point).
  const double h = d.hip_yaw_to_roll + d.thigh + d.shank + d.ankle_to_sole - 0.025;
  auto robot = op3::make_robot<double>();
  BipedData<op3::LegChain, double> rd;
  double x = 0.0;
  Vec<double, 6> ql, qr;
  for (int it = 0; it < 8; ++it) {
    Pose<double> X_l, X_r;
    X_l.p = Vec3<double>(x, d.hip_offset_y, -h);
    X_r.p = Vec3<double>(x, -d.hip_offset_y, -h);
    const auto rl = ik_l.solve(X_l), rr = ik_r.solve(X_r);
    REQUIRE(rl.ok());
    REQUIRE(rr.ok());
    ql = rl.q;
    qr = rr.q;
    const Vec3<double> com = center_of_mass(robot, rd, ql, qr);
    x += com.x() - x;  // sole under the CoM
  }
  JointVector q = JointVector::Zero(s.dof());
  q.segment<6>(0) = ql;
  q.segment<6>(6) = qr;
  s.reset(q);
  double worst_margin = 1e9;
  auto hold = [&](const sim::Frame& f) {
    if (f.time_s > 0.1) {
      const auto poly = sim::support_polygon(f.truth, 0.114, 0.053);  // the foot box, inner part
      worst_margin = std::min(worst_margin, sim::inside_margin(poly, f.truth.p_World_com.head<2>()));
    }
    return q;
  };
  sim::RunOptions opt;
  opt.duration_s = 10.0;
  const sim::RunReport r = sim::run(s, hold, opt);
  MESSAGE("OP3 stand: fell " << r.fell << ", CoM height " << s.truth().p_World_com.z() << " m, margin "
                             << 1000 * worst_margin << " mm, RTF " << r.real_time_factor);
  CHECK_FALSE(r.fell);
  CHECK(worst_margin > 0.0);
  CHECK(1.0 / s.timestep() >= 500.0);
  CHECK(s.truth().contact[0]);
  CHECK(s.truth().contact[1]);
}
