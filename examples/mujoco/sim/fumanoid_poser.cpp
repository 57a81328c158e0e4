#include "fumanoid_poser.hpp"

namespace legkit::sim {

FumanoidPoser::FumanoidPoser(const fumanoid::RobotGeometry<double>& geometry)
    : geometry_(geometry),
      ik_left_(fumanoid::Side::left, geometry.dimensions, geometry.leg_limits),
      ik_right_(fumanoid::Side::right, geometry.dimensions, geometry.leg_limits),
      robot_(fumanoid::make_robot<double>(geometry)) {
  q_left = fumanoid::nominal_stance(geometry.dimensions);
  q_right = q_left;
}

bool FumanoidPoser::leg(fumanoid::Side side, const Vec3<double>& p_Torso_sole, LegQ& q) {
  const auto& ik = side == fumanoid::Side::left ? ik_left_ : ik_right_;
  const auto r = ik.solve_torso(p_Torso_sole, 0.0);
  if (!r.ok()) return false;
  q = r.q;
  return true;
}

JointVector FumanoidPoser::whole_body(const LegQ& q_left, const LegQ& q_right) {
  JointVector q = JointVector::Zero(fumanoid_dof);
  q.segment<7>(0) = q_left;
  q.segment<7>(7) = q_right;
  return q;
}

Vec3<double> FumanoidPoser::com_torso(const LegQ& ql, const LegQ& qr) {
  return center_of_mass(robot_, robot_data_, ql, qr);
}

Pose<double> FumanoidPoser::X_Torso_sole(fumanoid::Side side, const LegQ& q) {
  const bool left = side == fumanoid::Side::left;
  return forward_kinematics(left ? robot_.left : robot_.right, left ? robot_data_.left : robot_data_.right, q);
}

Vec3<double> FumanoidPoser::p_Torso_sole_nominal(fumanoid::Side side) const {
  const double s = side == fumanoid::Side::left ? 1.0 : -1.0;
  return {0.0, s * geometry_.dimensions.hip_offset_y, -fumanoid::stance_height(geometry_.dimensions)};
}

JointVector FumanoidPoser::stance() {
  leg(fumanoid::Side::left, p_Torso_sole_nominal(fumanoid::Side::left), q_left);
  leg(fumanoid::Side::right, p_Torso_sole_nominal(fumanoid::Side::right), q_right);
  return whole_body(q_left, q_right);
}

bool FumanoidPoser::pose_over(const std::array<Vec3<double>, 2>& p_World_sole, const Eigen::Vector2d& com_xy,
                              double torso_height_m, JointVector& q, Vec3<double>& p_World_torso) {
  // Fixed point on the torso position: the CoM moves nearly one to one with
  // it; a few rounds bring the error far below a millimetre.
  Vec3<double> p = p_World_torso;
  p.z() = torso_height_m;
  LegQ ql = q_left, qr = q_right;
  for (int it = 0; it < 6; ++it) {
    if (!leg(fumanoid::Side::left, p_World_sole[0] - p, ql)) return false;
    if (!leg(fumanoid::Side::right, p_World_sole[1] - p, qr)) return false;
    const Vec3<double> com = p + com_torso(ql, qr);
    const Eigen::Vector2d e = com_xy - com.head<2>();
    p.head<2>() += e;
    if (e.norm() < 1e-7) break;
  }
  if (!leg(fumanoid::Side::left, p_World_sole[0] - p, ql)) return false;
  if (!leg(fumanoid::Side::right, p_World_sole[1] - p, qr)) return false;
  q_left = ql;
  q_right = qr;
  q = whole_body(ql, qr);
  p_World_torso = p;
  return true;
}

}  // namespace legkit::sim
