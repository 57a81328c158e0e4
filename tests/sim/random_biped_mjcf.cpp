// A seeded random biped as MJCF, for the importer's end-to-end test on robots
// nobody wrote by hand (tests/sim/CMakeLists.txt: import_random_biped_*):
// legs of every six-revolute family LegIk solves (hip Z-X-Y, Y-X-Z or X-Y-Z,
// knee Y, ankle Y-X or X-Y), random axis signs, offsets between the hip axes
// up to 4 cm and between the ankle axes up to 2 cm, placements tilted up to
// 10° (quaternions, axis-angle or Euler angles, as model files give them),
// joint anchors off their body's origin, a size from 0.5 to 2 times a kid-size
// robot's and random masses; the right leg the mirror image of the left.
// Above the pelvis a waist of 0-3 joints up to the torso, mirrored arms of 2-4
// joints and a head of 1-2, with random axes, signs and tilts.
//   usage: random_biped_mjcf SEED OUT.xml
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Rng {
  std::mt19937 g;
  double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(g); }
};

std::string v3(const Eigen::Vector3d& v) {
  std::ostringstream o;
  o.precision(17);
  o << v.x() << ' ' << v.y() << ' ' << v.z();
  return o.str();
}

/// One body of a chain: its placement, joint, mass; the left side's numbers, mirrored for the right.
struct Body {
  std::string name;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond R = Eigen::Quaterniond::Identity();
  int orientation_form = 0;  ///< 0 quat, 1 axisangle, 2 euler (xyz, radian)
  int axis = 1;              ///< 0 x, 1 y, 2 z
  int sign = 1;
  Eigen::Vector3d joint_pos = Eigen::Vector3d::Zero();
  double lower = 0, upper = 0;
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), inertia = Eigen::Vector3d::Ones();
};

/// The y-mirror of a placement rotation: R' = M R M with M = diag(1, −1, 1).
Eigen::Quaterniond mirrored(const Eigen::Quaterniond& q) { return {q.w(), -q.x(), q.y(), -q.z()}; }

std::string orientation(const Eigen::Quaterniond& q, int form) {
  std::ostringstream o;
  o.precision(17);
  if (form == 1) {
    const Eigen::AngleAxisd aa(q);
    o << " axisangle=\"" << v3(aa.axis()) << ' ' << aa.angle() << '"';
  } else if (form == 2) {
    // MuJoCo's default eulerseq "xyz" (intrinsic): R = Rx(a) Ry(b) Rz(c).
    const Eigen::Vector3d e = q.toRotationMatrix().eulerAngles(0, 1, 2);
    o << " euler=\"" << v3(e) << '"';
  } else {
    o << " quat=\"" << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << '"';
  }
  return o.str();
}

/// A chain of bodies nested in one another, `inner` written inside the last
/// one; `right`: the y-mirror of the numbers (the same axes, so a rotation
/// about x or z turns the other way and its range is mirrored).
void write_chain(std::ostream& out, const std::vector<Body>& chain, const std::string& prefix, bool right,
                 std::string indent, const std::function<void(std::ostream&, const std::string&)>& inner) {
  for (const Body& b : chain) {
    const Eigen::Vector3d p(b.p.x(), right ? -b.p.y() : b.p.y(), b.p.z());
    const Eigen::Quaterniond R = right ? mirrored(b.R) : b.R;
    const Eigen::Vector3d jp(b.joint_pos.x(), right ? -b.joint_pos.y() : b.joint_pos.y(), b.joint_pos.z());
    const Eigen::Vector3d c(b.com.x(), right ? -b.com.y() : b.com.y(), b.com.z());
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    a(b.axis) = b.sign;
    const bool flips = right && b.axis != 1;
    const double lo = flips ? -b.upper : b.lower, hi = flips ? -b.lower : b.upper;
    out << indent << "<body name=\"" << prefix << b.name << "\" pos=\"" << v3(p) << '"' << orientation(R, b.orientation_form)
        << ">\n";
    out << indent << "  <inertial pos=\"" << v3(c) << "\" mass=\"" << b.mass << "\" diaginertia=\"" << v3(b.inertia)
        << "\"/>\n";
    out << indent << "  <joint name=\"" << prefix << b.name << "_joint\" type=\"hinge\" pos=\"" << v3(jp) << "\" axis=\""
        << v3(a) << "\" limited=\"true\" range=\"" << lo << ' ' << hi << "\"/>\n";
    indent += "  ";
  }
  inner(out, indent);
  for (std::size_t i = chain.size(); i-- > 0;) {
    indent.resize(indent.size() - 2);
    out << indent << "</body>\n";
  }
}

/// A link of an upper-body chain: along `down` (m), any axis and sign, tilted
/// up to `tilt` rad unless `centred` (then turned about y only, so that the
/// waist stays on the plane of symmetry, as the importer finds it).
Body upper_link(Rng& r, double s, const std::string& name, const Eigen::Vector3d& p, double tilt, bool centred) {
  Body b;
  b.name = name;
  b.p = p;
  b.axis = r.pick(3);
  b.sign = r.pick(2) == 0 ? 1 : -1;
  b.orientation_form = r.pick(3);
  if (tilt > 0) {
    const Eigen::Vector3d axis =
        centred ? Eigen::Vector3d::UnitY() : Eigen::Vector3d(r.u(-1, 1), r.u(-1, 1), r.u(-1, 1)).normalized();
    b.R = Eigen::Quaterniond(Eigen::AngleAxisd(r.u(-tilt, tilt), axis));
  }
  if (!centred && r.pick(4) == 0) b.joint_pos = s * Eigen::Vector3d(r.u(-0.01, 0.01), r.u(-0.01, 0.01), r.u(-0.01, 0.01));
  b.lower = -r.u(0.3, 2.5);
  b.upper = r.u(0.3, 2.5);
  b.mass = s * s * s * r.u(0.02, 0.5);
  b.com = s * Eigen::Vector3d(r.u(-0.02, 0.02), centred ? 0.0 : r.u(-0.02, 0.02), r.u(-0.03, 0.03));
  b.inertia = b.mass * s * s * r.u(1e-4, 1e-3) * Eigen::Vector3d(r.u(1, 1.5), r.u(1, 1.5), r.u(1, 1.5));
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s SEED OUT.xml\n", argv[0]);
    return 2;
  }
  const unsigned seed = static_cast<unsigned>(std::strtoul(argv[1], nullptr, 10));
  Rng r{std::mt19937(seed)};
  const double s = r.u(0.5, 2.0);  // size against a kid-size robot's leg
  // Hip order (families of ik/leg_ik.hpp): Z-X-Y, Y-X-Z, X-Y-Z; ankle Y-X or X-Y.
  static constexpr std::array<std::array<int, 3>, 3> hips{{{2, 0, 1}, {1, 0, 2}, {0, 1, 2}}};
  const std::array<int, 3> hip = hips[static_cast<std::size_t>(r.pick(3))];
  const bool ankle_pitch_first = r.pick(2) == 0;
  std::vector<Body> leg(6);
  const char* names[6] = {"hip1", "hip2", "hip3", "knee", "ankle1", "ankle2"};
  const double tilt = 10.0 * 3.14159265358979323846 / 180.0;
  for (std::size_t i = 0; i < 6; ++i) {
    Body& b = leg[i];
    b.name = names[i];
    b.axis = i < 3 ? hip[i] : i == 3 ? 1 : (i == 4) == ankle_pitch_first ? 1 : 0;
    b.sign = r.pick(2) == 0 ? 1 : -1;
    b.orientation_form = r.pick(3);
    // Placements: the hip's first joint below and beside the pelvis; up to
    // 2.3 cm per axis (4 cm in all) between the hip axes, the thigh and shin,
    // up to 1.2 cm per axis (2 cm) between the ankle axes.
    if (i == 0) b.p = Eigen::Vector3d(s * r.u(-0.01, 0.01), s * r.u(0.03, 0.07), -s * r.u(0.0, 0.05));
    else if (i < 3) b.p = s * Eigen::Vector3d(r.u(-0.023, 0.023), r.u(-0.023, 0.023), r.u(-0.023, 0.023));
    else if (i == 3) b.p = Eigen::Vector3d(s * r.u(-0.01, 0.01), s * r.u(-0.01, 0.01), -s * r.u(0.08, 0.2));
    else if (i == 4) b.p = Eigen::Vector3d(s * r.u(-0.01, 0.01), s * r.u(-0.01, 0.01), -s * r.u(0.08, 0.2));
    else b.p = s * Eigen::Vector3d(r.u(-0.012, 0.012), r.u(-0.012, 0.012), r.u(-0.012, 0.012));
    // Tilted placements (up to 10°) on about half of the bodies.
    if (r.pick(2) == 0) {
      const Eigen::Vector3d axis = Eigen::Vector3d(r.u(-1, 1), r.u(-1, 1), r.u(-1, 1)).normalized();
      b.R = Eigen::Quaterniond(Eigen::AngleAxisd(r.u(-tilt, tilt), axis));
    }
    // A joint anchor off the body's origin on some joints (MJCF joint pos).
    if (r.pick(4) == 0) b.joint_pos = s * Eigen::Vector3d(r.u(-0.01, 0.01), r.u(-0.01, 0.01), r.u(-0.01, 0.01));
    const bool knee = i == 3;
    b.lower = knee ? -r.u(0.0, 0.1) : -r.u(0.3, 2.0);
    b.upper = knee ? r.u(2.0, 2.6) : r.u(0.3, 2.0);
    b.mass = s * s * s * r.u(0.05, 0.6);
    b.com = s * Eigen::Vector3d(r.u(-0.02, 0.02), r.u(-0.02, 0.02), r.u(-0.05, 0.0));
    // Principal moments within a factor 1.5 of each other: the triangle inequality holds.
    b.inertia = b.mass * s * s * r.u(1e-4, 1e-3) * Eigen::Vector3d(r.u(1, 1.5), r.u(1, 1.5), r.u(1, 1.5));
  }
  const Eigen::Vector3d sole_box(s * 0.06, s * 0.035, 0.004);
  const Eigen::Vector3d sole_pos(s * r.u(0.0, 0.02), s * r.u(-0.005, 0.005), -s * r.u(0.02, 0.04) - 0.004);
  const double pelvis_mass = s * s * s * r.u(0.5, 2.0);

  // The upper body: a waist of 0-3 joints on the plane of symmetry up to the
  // torso (its last body; with none, the limbs hang from the pelvis), arms of
  // 2-4 joints at the torso's sides, a head of 1-2 joints on top.
  const int n_waist = r.pick(4), n_arm = 2 + r.pick(3), n_head = 1 + r.pick(2);
  std::vector<Body> waist, arm, head;
  for (int i = 0; i < n_waist; ++i) {
    waist.push_back(upper_link(r, s, "waist" + std::to_string(i + 1),
                               s * Eigen::Vector3d(r.u(-0.02, 0.02), 0.0, i == 0 ? r.u(0.03, 0.08) : r.u(0.0, 0.04)), tilt, true));
    if (i + 1 == n_waist) {  // the torso: its joint on its frame (the importer's condition)
      waist.back().sign = 1;
      waist.back().R = Eigen::Quaterniond::Identity();
    }
  }
  for (int i = 0; i < n_arm; ++i)
    arm.push_back(upper_link(r, s, "arm" + std::to_string(i + 1),
                             i == 0 ? Eigen::Vector3d(s * r.u(-0.02, 0.02), s * r.u(0.06, 0.1), s * r.u(0.05, 0.15))
                                    : s * Eigen::Vector3d(r.u(-0.02, 0.02), r.u(-0.02, 0.02), -r.u(0.0, 0.1)),
                             tilt, false));
  for (int i = 0; i < n_head; ++i)
    head.push_back(upper_link(r, s, "head" + std::to_string(i + 1),
                              s * Eigen::Vector3d(r.u(-0.02, 0.02), 0.0, i == 0 ? r.u(0.1, 0.2) : r.u(0.0, 0.03)), 0.0, true));

  const char* xyz = "XYZ";
  char topology[160];
  std::snprintf(topology, sizeof topology, "hip %c-%c-%c, knee Y, ankle %s, size %.2f; waist %d, arms %d, head %d joints",
                xyz[hip[0]], xyz[hip[1]], xyz[hip[2]], ankle_pitch_first ? "Y-X" : "X-Y", s, n_waist, n_arm, n_head);
  std::printf("random biped %u: %s\n", seed, topology);
  std::ofstream out(argv[2]);
  out.precision(17);
  out << "<!-- legkit random biped, seed " << seed << " (tests/sim/random_biped_mjcf.cpp): " << topology << "; numbers made up. -->\n";
  out << "<mujoco model=\"random_biped_" << seed << "\">\n  <compiler angle=\"radian\"/>\n  <worldbody>\n";
  out << "    <body name=\"pelvis\" pos=\"0 0 " << 0.6 * s << "\">\n      <freejoint/>\n";
  out << "      <inertial pos=\"" << v3(s * Eigen::Vector3d(r.u(-0.01, 0.01), 0, r.u(0.0, 0.05))) << "\" mass=\"" << pelvis_mass
      << "\" diaginertia=\"" << v3(pelvis_mass * s * s * Eigen::Vector3d(2e-3, 2e-3, 2e-3)) << "\"/>\n";
  const auto sole = [&](bool right) {
    return [&, right](std::ostream& o, const std::string& indent) {
      o << indent << "<geom name=\"" << (right ? "r_" : "l_") << "sole\" type=\"box\" size=\"" << v3(sole_box) << "\" pos=\""
        << v3(Eigen::Vector3d(sole_pos.x(), right ? -sole_pos.y() : sole_pos.y(), sole_pos.z())) << "\" mass=\"0\"/>\n";
    };
  };
  write_chain(out, leg, "l_", false, "      ", sole(false));
  write_chain(out, leg, "r_", true, "      ", sole(true));
  write_chain(out, waist, "", false, "      ", [&](std::ostream& o, const std::string& indent) {
    write_chain(o, arm, "l_", false, indent, [](std::ostream&, const std::string&) {});
    write_chain(o, arm, "r_", true, indent, [](std::ostream&, const std::string&) {});
    write_chain(o, head, "", false, indent, [](std::ostream&, const std::string&) {});
  });
  out << "    </body>\n  </worldbody>\n</mujoco>\n";
  return out ? 0 : 1;
}
