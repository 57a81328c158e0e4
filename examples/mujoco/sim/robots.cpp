#include "robots.hpp"

#include "xml_util.hpp"

#include "legkit/robots/unitree_g1.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <utility>

namespace legkit::sim {

RobotDescription fumanoid_description(const fumanoid::RobotGeometry<double>& geometry,
                                      const FumanoidModelOptions& options) {
  RobotDescription r;
  r.name = "fumanoid";
  r.mjcf = fumanoid_mjcf(geometry, options);
  const auto names = fumanoid_joint_names();
  r.joints.assign(names.begin(), names.end());
  r.torso_body = "torso";
  r.foot_bodies = {"l_sole_link", "r_sole_link"};  // the sole frame: origin on the sole (readings.hpp foot frame)
  for (std::size_t c = 0; c < 4; ++c) {
    r.load_cell_sensors[0][c] = std::string("l_load_") + load_cell_suffix[c];
    r.load_cell_sensors[1][c] = std::string("r_load_") + load_cell_suffix[c];
  }
  r.gyro_sensor = "imu_gyro";
  r.accel_sensor = "imu_accel";
  r.command_resolution_rad = options.leg_servo.resolution_rad;
  return r;
}

std::array<std::string, op3_dof> op3_joint_names() {
  return {"l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee", "l_ank_pitch", "l_ank_roll",
          "r_hip_yaw", "r_hip_roll", "r_hip_pitch", "r_knee", "r_ank_pitch", "r_ank_roll",
          "l_sho_pitch", "l_sho_roll", "l_el", "r_sho_pitch", "r_sho_roll", "r_el",
          "head_pan", "head_tilt"};
}

namespace {
void insert_after(std::string& doc, const std::string& tag, const std::string& text) {
  const auto at = doc.find(tag);
  if (at == std::string::npos) throw std::runtime_error("legkit_sim: the shipped model has no " + tag);
  doc.insert(at + tag.size(), "\n" + text);
}
void replace(std::string& doc, const std::string& from, const std::string& to) {
  const auto at = doc.find(from);
  if (at == std::string::npos) throw std::runtime_error("legkit_sim: the shipped model has no " + from);
  doc.replace(at, from.size(), to);
}

/// Torque limits of the G1's actuated joints, N·m: g1.xml's actuatorfrcrange (Menagerie, Unitree's datasheet values).
const std::array<std::pair<std::string, int>, 29> g1_torque_limits_Nm{{
    {"left_hip_pitch_joint", 88}, {"left_hip_roll_joint", 139}, {"left_hip_yaw_joint", 88},
    {"left_knee_joint", 139}, {"left_ankle_pitch_joint", 50}, {"left_ankle_roll_joint", 50},
    {"right_hip_pitch_joint", 88}, {"right_hip_roll_joint", 139}, {"right_hip_yaw_joint", 88},
    {"right_knee_joint", 139}, {"right_ankle_pitch_joint", 50}, {"right_ankle_roll_joint", 50},
    {"waist_yaw_joint", 88}, {"waist_roll_joint", 50}, {"waist_pitch_joint", 50},
    {"left_shoulder_pitch_joint", 25}, {"left_shoulder_roll_joint", 25}, {"left_shoulder_yaw_joint", 25},
    {"left_elbow_joint", 25}, {"left_wrist_roll_joint", 25}, {"left_wrist_pitch_joint", 5},
    {"left_wrist_yaw_joint", 5},
    {"right_shoulder_pitch_joint", 25}, {"right_shoulder_roll_joint", 25}, {"right_shoulder_yaw_joint", 25},
    {"right_elbow_joint", 25}, {"right_wrist_roll_joint", 25}, {"right_wrist_pitch_joint", 5},
    {"right_wrist_yaw_joint", 5},
}};
}  // namespace

RobotDescription op3_description(const WorldOptions& world) {
  RobotDescription r;
  r.name = "op3";
  std::string doc = op3_nomesh_xml();
  // 500 Hz (MuJoCo's default step, kept explicit), standard gravity.
  insert_after(doc, "<mujoco model=\"robotis_op3\">",
               "  <option timestep=\"0.002\" gravity=\"0 0 -9.80665\" integrator=\"Euler\"/>");
  insert_after(doc, "<asset>", world_asset_mjcf());
  insert_after(doc, "<worldbody>", world_body_mjcf(world));
  // Foot pressure sensors, as the walker needs them (thesis §8: "the walker
  // needs pressure sensors in both feet"; assumed, the model has none): one
  // touch site per quadrant of each sole (the two foot boxes' footprint,
  // x −0.0395..0.0875, |y| up to 0.0515 m in the ankle-roll frame), in
  // legkit::load_cell order; and an IMU (gyro, accelerometer) at the torso site.
  std::string sensors = "  <sensor>\n";
  for (const char* p : {"l_", "r_"}) {
    const double side = p[0] == 'l' ? 1.0 : -1.0, cx = 0.024, cy = 0.0125 * side, dx = 0.03175, dy = 0.0195;
    std::string sites;
    for (std::size_t c = 0; c < 4; ++c) {
      const double x = cx + (c >= 2 ? dx : -dx), y = cy + (c % 2 == 0 ? dy : -dy);
      const std::string name = std::string(p) + "cell_" + load_cell_suffix[c];
      sites += "                  <site name=\"" + name + "\" type=\"box\" pos=\"" + detail::vec(x, y, -0.0305) +
               "\" size=\"" + detail::vec(dx + 0.003, dy + 0.003, 0.006) + "\"/>\n";
      sensors += "    <touch name=\"" + std::string(p) + "load_" + load_cell_suffix[c] + "\" site=\"" + name + "\"/>\n";
      r.load_cell_sensors[p[0] == 'l' ? 0 : 1][c] = std::string(p) + "load_" + load_cell_suffix[c];
    }
    insert_after(doc, std::string("<joint name=\"") + p + "ank_roll\" axis=\"1 0 0\" />", sites);
  }
  sensors += "    <gyro name=\"imu_gyro\" site=\"torso\"/>\n    <accelerometer name=\"imu_accel\" site=\"torso\"/>\n  </sensor>\n";
  const auto end = doc.rfind("</mujoco>");
  if (end == std::string::npos) throw std::runtime_error("legkit_sim: OP3 model has no </mujoco>");
  doc.insert(end, sensors);
  r.gyro_sensor = "imu_gyro";
  r.accel_sensor = "imu_accel";
  r.mjcf = std::move(doc);
  const auto names = op3_joint_names();
  r.joints.assign(names.begin(), names.end());
  r.torso_body = "body_link";
  r.foot_bodies = {"l_ank_roll_link", "r_ank_roll_link"};
  // The sole point (legkit/robots/op3.hpp): below the crossing of the ankle
  // axes, 0.0241 m ahead of the ankle-roll body origin, on the foot box's bottom face.
  r.p_Foot_sole = {Eigen::Vector3d(0.0241, 0.0, -0.0305), Eigen::Vector3d(0.0241, 0.0, -0.0305)};
  r.command_resolution_rad = dynamixel_p2_resolution_rad;  // XM430, Protocol 2.0
  return r;
}

RobotDescription unitree_g1_description(const WorldOptions& world) {
  static_assert(unitree_g1::BodyChains::dof == unitree_g1_dof);
  RobotDescription r;
  r.name = "unitree_g1";
  std::string doc = unitree_g1_nomesh_xml();
  // The model's own integrator, MuJoCo's default 2 ms step made explicit, standard gravity.
  replace(doc, "<option integrator=\"implicit\" />",
          "<option timestep=\"0.002\" gravity=\"0 0 -9.80665\" integrator=\"implicit\"/>");
  insert_after(doc, "<asset>", world_asset_mjcf());
  insert_after(doc, "<worldbody>", world_body_mjcf(world));
  r.mjcf = std::move(doc);
  // The original's servos are critically damped (dampratio="1", which 2.2.2 lacks:
  // the mesh-free copy has pure P servos; shared/data/unitree_g1/README.md).
  r.servo_damping_ratio = 1.0;
  // Names, feet and sole points from the generated port (one source).
  r.joints.assign(unitree_g1::joint_names.begin(), unitree_g1::joint_names.end());
  // The servo torque limits of the original g1.xml (its joints' actuatorfrcrange,
  // which 2.2.2 lacks and the mesh-free copy dropped), in the joints' order.
  for (const std::string& joint : r.joints) {
    const auto it = std::find_if(g1_torque_limits_Nm.begin(), g1_torque_limits_Nm.end(),
                                 [&](const auto& e) { return e.first == joint; });
    if (it == g1_torque_limits_Nm.end()) throw std::runtime_error("legkit_sim: no G1 torque limit for " + joint);
    r.servo_torque_limits_Nm.push_back(double(it->second));
  }
  r.torso_body = unitree_g1::root_body;  // the free-floating root (the harness' "torso" body)
  for (std::size_t f = 0; f < 2; ++f) {
    r.foot_bodies[f] = unitree_g1::foot_bodies[f];
    const auto& p = unitree_g1::p_Foot_sole[f];
    r.p_Foot_sole[f] = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  r.gyro_sensor = "imu-pelvis-angular-velocity";
  r.accel_sensor = "imu-pelvis-linear-acceleration";
  r.command_resolution_rad = 0.0;  // not modelled
  return r;
}

}  // namespace legkit::sim
