// A short tour of legkit's kinematics on the FUmanoid (thesis §4.1, §5):
// the robot's numbers, the standing pose, a forward step through the numeric
// IK, the whole-robot CoM and its Jacobian, and a CoM shift over one foot.
#include "legkit/legkit.hpp"

#include <cstdio>

using namespace legkit;
namespace fu = legkit::fumanoid;

int main() {
  const fu::RobotGeometry<double> geometry;  // the defaults; a team overwrites them from calibration
  const auto robot = fu::make_robot<double>(geometry);
  BipedData<fu::LegChain, double> data;
  const auto q_stance = fu::nominal_stance<double>();

  const Vec3<double> p_com = center_of_mass(robot, data, q_stance, q_stance);
  const double ground_z = -fu::stance_height<double>();
  std::printf("FUmanoid: %.2f kg, %d DoF per leg; standing CoM %.3f m above the soles\n", robot.total_mass,
              fu::LegChain::dof, p_com.z() - ground_z);
  const Pose<double>& X_TorsoSoleL = data.left.X_BaseTip();
  std::printf("left sole in the torso frame: (%.3f, %.3f, %.3f) m\n", X_TorsoSoleL.p.x(), X_TorsoSoleL.p.y(),
              X_TorsoSoleL.p.z());

  // The 6x7 Jacobian of the left sole: the knee columns have no angular part (thesis §5.2).
  Mat<double, 6, 7> J_sole;
  jacobian(robot.left, data.left, q_stance, J_sole);
  std::printf("KNEE_TOP column: linear (%.3f, %.3f, %.3f), angular norm %.1f\n", J_sole(0, fu::KNEE_TOP),
              J_sole(1, fu::KNEE_TOP), J_sole(2, fu::KNEE_TOP), J_sole.col(fu::KNEE_TOP).tail<3>().norm());

  // A 5 cm forward step with the left foot, sole level, by the numeric IK.
  PoseTask<double> step;
  step.X_target = X_TorsoSoleL;
  step.X_target.p.x() += 0.05;
  // HIP_PITCH and FOOT_PITCH stay put, as the walker holds them (thesis §5.1).
  IkOptions<double> options;
  options.locked = (1ull << fu::HIP_PITCH) | (1ull << fu::FOOT_PITCH);
  const auto r = solve_ik(robot.left, data.left, q_stance, options, step);
  std::printf("numeric IK for a 5 cm step: %s after %d iterations, error %.1e m\n", to_string(r.status),
              r.iterations, r.position_error);
  std::printf("  KNEE_TOP %.3f rad, KNEE_BOTTOM %.3f rad, HIP_PITCH %.2e rad\n", r.q(fu::KNEE_TOP),
              r.q(fu::KNEE_BOTTOM), r.q(fu::HIP_PITCH));

  // The geometric IK of thesis §5.1 gives the same angles in closed form.
  const fu::LegIk<double> leg_ik(fu::Side::left, geometry.dimensions, geometry.leg_limits);
  const auto g = leg_ik.solve_torso(step.X_target.p, 0.0);
  std::printf("geometric IK for the same step: %s, largest difference to the numeric IK %.1e rad\n",
              to_string(g.status), (g.q - r.q).cwiseAbs().maxCoeff());

  // Whole-robot CoM Jacobian: how the CoM moves per radian of each left-leg joint.
  Mat<double, 3, 7> J_com_l, J_com_r;
  center_of_mass(robot, data, q_stance, q_stance);
  com_jacobian(robot, data, J_com_l, J_com_r);
  std::printf("dCoM/dHIP_ROLL (left): (%.4f, %.4f, %.4f) m/rad\n", J_com_l(0, fu::HIP_ROLL),
              J_com_l(1, fu::HIP_ROLL), J_com_l(2, fu::HIP_ROLL));

  // An unreachable target is reported, and the answer stays safe.
  step.X_target.p.z() -= 0.5;
  const auto bad = solve_ik(robot.left, data.left, q_stance, IkOptions<double>{}, step);
  std::printf("target 0.5 m below the sole: %s, joints within limits: %s\n", to_string(bad.status),
              robot.left.within_limits(bad.q) ? "yes" : "no");
  return r.ok() && !bad.ok() ? 0 : 1;
}
