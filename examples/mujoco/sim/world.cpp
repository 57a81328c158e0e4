#include "world.hpp"

#include "xml_util.hpp"

#include <Eigen/Geometry>

namespace legkit::sim {

Eigen::Vector3d PendulumParams::pivot() const {
  const Eigen::Vector3d d = push_dir.normalized();
  // Vertical rod: the bob centre one radius behind the impact point.
  return p_World_impact - bob_radius_m * d + Eigen::Vector3d(0.0, 0.0, length_m);
}

Eigen::Vector3d PendulumParams::axis() const {
  return Eigen::Vector3d::UnitZ().cross(push_dir.normalized());
}

std::string world_asset_mjcf() {
  return R"(    <texture name="carpet" type="2d" builtin="checker" rgb1="0.18 0.45 0.2" rgb2="0.2 0.5 0.22" width="64" height="64"/>
    <material name="carpet" texture="carpet" texrepeat="12 8"/>
)";
}

std::string world_body_mjcf(const WorldOptions& o) {
  using detail::num;
  using detail::vec;
  const FloorParams& f = o.floor;
  std::string s;
  s += "    <light name=\"sun\" pos=\"0 0 4\" dir=\"0 0 -1\" directional=\"true\"/>\n";
  // A plane collides everywhere; its size is the field drawn and the bounds
  // a walk test checks against (leaving the field).
  s += "    <geom name=\"" + std::string(floor_geom_name) + "\" type=\"plane\" size=\"" +
       vec(0.5 * f.length_m, 0.5 * f.width_m, 0.05) + "\" material=\"carpet\" contype=\"1\" conaffinity=\"1\"" +
       " condim=\"3\" friction=\"" + vec(f.friction_slide, f.friction_torsion_m, f.friction_roll_m) +
       "\" solref=\"" + num(f.solref_time_s) + " " + num(f.solref_damping_ratio) + "\"/>\n";
  if (o.pendulum) {
    const PendulumParams& p = *o.pendulum;
    const double m = p.bob_mass_kg, r = p.bob_radius_m, L = p.length_m;
    const double I = 0.4 * m * r * r;  // solid sphere
    s += "    <body name=\"" + std::string(pendulum_body_name) + "\" pos=\"" + vec(p.pivot()) + "\">\n";
    s += "      <joint name=\"" + std::string(pendulum_joint_name) + "\" type=\"hinge\" axis=\"" + vec(p.axis()) +
         "\" damping=\"0\" armature=\"0\" frictionloss=\"0\" limited=\"false\"/>\n";
    s += "      <inertial pos=\"0 0 " + num(-L) + "\" mass=\"" + num(m) + "\" diaginertia=\"" + vec(I, I, I) + "\"/>\n";
    s += "      <geom name=\"pendulum_rod\" type=\"capsule\" fromto=\"0 0 0 0 0 " + num(-(L - r)) +
         "\" size=\"0.003\" contype=\"0\" conaffinity=\"0\" rgba=\"0.6 0.6 0.6 1\"/>\n";
    s += "      <geom name=\"" + std::string(pendulum_bob_geom_name) + "\" type=\"sphere\" pos=\"0 0 " + num(-L) +
         "\" size=\"" + num(r) + "\" contype=\"1\" conaffinity=\"1\" condim=\"3\" friction=\"0.3 0.005 0.0001\"" +
         " rgba=\"0.8 0.2 0.2 1\"/>\n";
    s += "    </body>\n";
  }
  if (o.ball) {
    const BallParams& b = *o.ball;
    const double I = 2.0 / 3.0 * b.mass_kg * b.radius_m * b.radius_m;  // thin shell
    s += "    <body name=\"" + std::string(ball_body_name) + "\" pos=\"" + vec(b.p_World_xy.x(), b.p_World_xy.y(), b.radius_m) +
         "\">\n      <freejoint name=\"ball\"/>\n";
    s += "      <inertial pos=\"0 0 0\" mass=\"" + num(b.mass_kg) + "\" diaginertia=\"" + vec(I, I, I) + "\"/>\n";
    s += "      <geom name=\"" + std::string(ball_geom_name) + "\" type=\"sphere\" size=\"" + num(b.radius_m) +
         "\" contype=\"1\" conaffinity=\"1\" condim=\"6\" friction=\"" +
         vec(b.friction_slide, b.friction_torsion_m, b.friction_roll_m) + "\" rgba=\"1 0.5 0 1\"/>\n";
    s += "    </body>\n";
  }
  return s;
}

}  // namespace legkit::sim
