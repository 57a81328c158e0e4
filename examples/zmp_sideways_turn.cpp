// Offline ZMP work of thesis §6.3.2 (digest §5.2, §5.3), reproduced for the FUmanoid:
// footsteps -> ZMP reference -> CoM trajectory (preview control) -> torso position so
// that the whole-body CoM equals the CoM target (CoM IK, both feet; each leg by the
// geometric IK of thesis §5.1) -> leg joints. Writes zmp_<case>.csv, zmp_<case>.gp and,
// if gnuplot exists, zmp_<case>.png into output_dir (default: the current directory),
// and prints the linear-ramp parameters of the lateral and turn oscillators.
//
//   build/<dir>/examples/zmp_sideways_turn [output_dir]
//   build/release/examples/zmp_sideways_turn docs/img   # the committed PNGs (repo root)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "legkit/chain/biped.hpp"
#include "legkit/ik/fumanoid_leg_ik.hpp"
#include "legkit/robots/fumanoid.hpp"
#include "legkit/zmp/com_trajectory.hpp"

namespace {
namespace fu = legkit::fumanoid;
namespace zmp = legkit::zmp;
using Robot = legkit::Biped<fu::LegChain, double>;
using Q7 = legkit::Vec<double, fu::LEG_DOF>;

struct Kinematics {  // the whole robot for the CoM, the geometric IK for each leg
  Robot robot;
  fu::LegIk<double> leg_ik[2];  // left, right
};

// Timing: 4 steps/s as in the thesis' results (§8); 20 % of each step in double
// support (assumed, the thesis gives no split). Foot lift 2 cm (assumed).
constexpr double kSingleSupport_s = 0.20, kDoubleSupport_s = 0.05, kLift_m = 0.02;
constexpr double kDt_s = 0.005;  // Kajita 2003
constexpr double kPi = legkit::pi_v<double>;

struct Placement {  // a foot on the ground, world frame
  double x, y, yaw;
};
struct Plan {  // ZMP footsteps; foot[i] = side of footstep i (-1: stance mid-point)
  std::vector<zmp::Footstep<double>> steps;
  std::vector<int> foot;  // 0 left, 1 right
};

zmp::Footstep<double> footstep(const Placement& p, double ss, double ds) {
  zmp::Footstep<double> f;
  f.p_W_foot_m << p.x, p.y;
  f.yaw_rad = p.yaw;
  f.single_support_s = ss;
  f.double_support_s = ds;
  return f;
}

// n_moves foot moves, the left foot first; move(k, side, placement) gives the k-th.
template <class Move>
Plan make_plan(const Placement& left0, const Placement& right0, int n_moves, Move move) {
  Plan p;
  Placement feet[2] = {left0, right0};
  auto mid = [&] {
    return Placement{(feet[0].x + feet[1].x) / 2, (feet[0].y + feet[1].y) / 2,
                     (feet[0].yaw + feet[1].yaw) / 2};
  };
  // stand for one preview horizon first: a step that is already in the window at t = 0
  // would start the CoM from rest with a jerk transient
  p.steps.push_back(footstep(mid(), 1.6, 0.1));
  p.foot.push_back(-1);
  p.steps.push_back(footstep(feet[1], kSingleSupport_s, kDoubleSupport_s));  // right supports
  p.foot.push_back(1);
  for (int k = 0; k < n_moves; ++k) {
    const int side = k % 2;  // left, right, left, ...
    feet[side] = move(k, side, feet[side]);
    const bool last = k + 1 == n_moves;  // the closing move: the ZMP goes to the mid-point
    if (!last) {
      p.steps.push_back(footstep(feet[side], kSingleSupport_s, kDoubleSupport_s));
      p.foot.push_back(side);
    } else {
      p.steps.push_back(footstep(mid(), 1.0, 0.0));
      p.foot.push_back(-1);
      p.steps[p.steps.size() - 2].double_support_s = 0.1;
    }
  }
  return p;
}

struct Sample {  // one row of the CSV
  double t, zr[2], zl[2], zm[2], com_target[2], com_real[3], torso[3];
  Placement foot_pose[2];
  double foot_z[2];
  Q7 q[2];
  int support;  // 0 left, 1 right, -1 double support
};

// Foot poses at time t: the foot of footstep i+1 swings during the single support of
// footstep i, linearly in x, y, yaw (thesis §6.3.2) and lifted on a sine.
void feet_at(const Plan& plan, const std::vector<Placement>& moves_to, const Placement start[2],
            double t, Placement out[2], double z[2], int* support) {
  out[0] = start[0];
  out[1] = start[1];
  z[0] = z[1] = 0;
  *support = -1;
  double t0 = 0;
  std::size_t move = 0;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const double ss = plan.steps[i].single_support_s;
    const bool swings = plan.foot[i] >= 0 && move < moves_to.size();
    if (swings) {
      const int sw = 1 - plan.foot[i];
      const Placement& a = out[sw];
      const Placement& b = moves_to[move];
      if (t < t0) break;
      if (t < t0 + ss) {
        const double s = (t - t0) / ss;
        out[sw] = {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.yaw + s * (b.yaw - a.yaw)};
        z[sw] = kLift_m * std::sin(kPi * s);
        *support = plan.foot[i];
        return;
      }
      out[sw] = b;
      ++move;
    }
    t0 += ss + plan.steps[i].double_support_s;
  }
}

legkit::Pose<double> pose_w(double x, double y, double z, double yaw) {
  legkit::Pose<double> X;
  X.R = legkit::rot_z(yaw);
  X.p << x, y, z;
  return X;
}

// CoM IK for both feet: find the torso position (height and heading given) so that
// the whole-body CoM equals c_target. Each leg by the geometric leg IK of thesis §5.1
// (closed form, HIP_PITCH and FOOT_PITCH held at 0, the sole level); the torso by a
// fixed-point iteration on center_of_mass(): the CoM follows the torso with a gain
// below 1 (the feet stay put), so adding the CoM error to the torso contracts.
bool com_ik(const Kinematics& kin, legkit::BipedData<fu::LegChain, double>& data,
            const Placement feet[2], const double foot_z[2], const double c_target[2],
            double torso_z, double torso_yaw, double torso_xy[2], Q7 q[2], double com_real[3]) {
  for (int it = 0; it < 30; ++it) {
    const legkit::Pose<double> X_WT = pose_w(torso_xy[0], torso_xy[1], torso_z, torso_yaw);
    const legkit::Pose<double> X_TW = X_WT.inverse();
    for (int s = 0; s < 2; ++s) {
      const legkit::Vec3<double> p_TorsoSole =
          X_TW * legkit::Vec3<double>(feet[s].x, feet[s].y, foot_z[s]);
      const auto r = kin.leg_ik[s].solve_torso(p_TorsoSole, feet[s].yaw - torso_yaw);
      if (!r.ok()) {
        std::fprintf(stderr, "leg IK failed: %s\n", legkit::to_string(r.status));
        return false;
      }
      q[s] = r.q;
    }
    const legkit::Vec3<double> c_T = legkit::center_of_mass(kin.robot, data, q[0], q[1]);
    const legkit::Vec3<double> c_W = X_WT * c_T;
    const double ex = c_target[0] - c_W.x(), ey = c_target[1] - c_W.y();
    com_real[0] = c_W.x(), com_real[1] = c_W.y(), com_real[2] = c_W.z();
    if (std::hypot(ex, ey) < 1e-7) return true;
    torso_xy[0] += ex;
    torso_xy[1] += ey;
  }
  std::fprintf(stderr, "CoM IK did not converge\n");
  return false;
}

struct Case {
  std::string name;
  Plan plan;
  std::vector<Placement> moves;
  Placement start[2];
};

template <class Move>
Case make_case(const std::string& name, int n_moves, Move move) {
  const double half = fu::LegDimensions<double>{}.hip_offset_y;
  Case c;
  c.name = name;
  c.start[0] = {0, half, 0};
  c.start[1] = {0, -half, 0};
  c.plan = make_plan(c.start[0], c.start[1], n_moves, move);
  Placement feet[2] = {c.start[0], c.start[1]};
  for (int k = 0; k < n_moves; ++k) c.moves.push_back(feet[k % 2] = move(k, k % 2, feet[k % 2]));
  return c;
}

// Runs one case; returns the samples (empty on failure).
std::vector<Sample> run(const Case& c, const zmp::PreviewController<double>& pc,
                        const Kinematics& kin, double torso_z) {
  const auto traj = zmp::generate_com_trajectory(pc, c.plan.steps, 0.5);
  if (!traj) {
    std::fprintf(stderr, "%s: %s\n", c.name.c_str(), zmp::to_string(traj.error()));
    return {};
  }
  legkit::BipedData<fu::LegChain, double> data;
  Q7 q[2] = {fu::nominal_stance<double>(), fu::nominal_stance<double>()};
  double torso_xy[2] = {traj->com_m(0, 0), traj->com_m(0, 1)};
  std::vector<Sample> out;
  for (Eigen::Index k = 0; k < traj->size(); ++k) {
    Sample s{};
    s.t = double(k) * kDt_s;
    for (int a = 0; a < 2; ++a) {
      s.zr[a] = traj->zmp_ref_m(k, a);
      s.zl[a] = traj->zmp_m(k, a);
      s.com_target[a] = traj->com_m(k, a);
    }
    feet_at(c.plan, c.moves, c.start, s.t, s.foot_pose, s.foot_z, &s.support);
    const double yaw = 0.5 * (s.foot_pose[0].yaw + s.foot_pose[1].yaw);  // torso heading
    if (!com_ik(kin, data, s.foot_pose, s.foot_z, s.com_target, torso_z, yaw, torso_xy, q,
                s.com_real))
      return {};
    s.torso[0] = torso_xy[0], s.torso[1] = torso_xy[1], s.torso[2] = yaw;
    s.q[0] = q[0], s.q[1] = q[1];
    out.push_back(s);
  }
  // ZMP of the realised whole-body CoM (point mass, height varying): c − c_z·c̈/(g + c̈_z)
  for (std::size_t k = 1; k + 1 < out.size(); ++k) {
    double acc[3];
    for (int a = 0; a < 3; ++a)
      acc[a] = (out[k + 1].com_real[a] - 2 * out[k].com_real[a] + out[k - 1].com_real[a]) /
               (kDt_s * kDt_s);
    for (int a = 0; a < 2; ++a)
      out[k].zm[a] =
          out[k].com_real[a] - out[k].com_real[2] * acc[a] / (legkit::gravity_v<double> + acc[2]);
  }
  out.front().zm[0] = out.front().zr[0], out.front().zm[1] = out.front().zr[1];
  out.back().zm[0] = out.back().zr[0], out.back().zm[1] = out.back().zr[1];
  return out;
}

void write_csv(const std::string& path, const std::vector<Sample>& v) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return;
  std::fprintf(f, "t,zmp_ref_x,zmp_ref_y,zmp_lipm_x,zmp_lipm_y,zmp_body_x,zmp_body_y,com_x,com_y,"
                  "com_body_x,com_body_y,com_body_z,torso_x,torso_y,torso_yaw,support");
  const char* names[] = {"hip_yaw", "hip_roll", "hip_pitch", "knee_top", "knee_bottom",
                         "foot_pitch", "foot_roll"};
  for (const char* side : {"l", "r"}) {
    std::fprintf(f, ",foot_%s_x,foot_%s_y,foot_%s_z,foot_%s_yaw", side, side, side, side);
    for (const char* n : names) std::fprintf(f, ",%s_%s", side, n);
  }
  std::fprintf(f, "\n");
  for (const Sample& s : v) {
    std::fprintf(f, "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d",
                 s.t, s.zr[0], s.zr[1], s.zl[0], s.zl[1], s.zm[0], s.zm[1], s.com_target[0],
                 s.com_target[1], s.com_real[0], s.com_real[1], s.com_real[2], s.torso[0],
                 s.torso[1], s.torso[2], s.support);
    for (int l = 0; l < 2; ++l) {
      std::fprintf(f, ",%.6f,%.6f,%.6f,%.6f", s.foot_pose[l].x, s.foot_pose[l].y, s.foot_z[l],
                   s.foot_pose[l].yaw);
      for (int j = 0; j < fu::LEG_DOF; ++j) std::fprintf(f, ",%.6f", s.q[l](j));
    }
    std::fprintf(f, "\n");
  }
  std::fclose(f);
}

// CSV columns: 1 t, 2/3 ZMP ref x/y, 4/5 LIPM ZMP, 6/7 whole-body ZMP, 8/9 CoM target,
// 22 / 33 left / right HIP_ROLL, 21 / 32 left / right HIP_YAW.
void plot(const std::string& dir, const std::string& name, const std::string& title, bool turn) {
  const std::string gp = dir + "/zmp_" + name + ".gp", csv = dir + "/zmp_" + name + ".csv";
  std::FILE* f = std::fopen(gp.c_str(), "w");
  if (!f) return;
  auto axis = [&](int col, const char* label) {
    std::fprintf(f,
                 "set ylabel '%s [m]'\nplot '%s' u 1:%d w l lw 2 t 'ZMP reference', '' u 1:%d w l "
                 "dt 2 lw 2 t 'ZMP (LIPM of CoM)', '' u 1:%d w l lw 1 t 'ZMP (whole-body CoM)', "
                 "'' u 1:%d w l lw 2 t 'CoM'\n",
                 label, csv.c_str(), col, col + 2, col + 4, col + 6);
  };
  std::fprintf(f,
               "set terminal pngcairo size 1000,%d font 'sans,10'\nset output '%s/zmp_%s.png'\n"
               "set termoption noenhanced\nset datafile separator ','\nset key outside right\n"
               "set rmargin 28\nset grid\n"
               "set multiplot layout %d,1 title '%s'\n",
               turn ? 900 : 650, dir.c_str(), name.c_str(), turn ? 3 : 2, title.c_str());
  if (turn) axis(2, "x");
  axis(3, "y");
  std::fprintf(f,
               "set ylabel '%s [rad]'\nset xlabel 't [s]'\nplot '%s' u 1:%d w l lw 2 t 'left', "
               "'' u 1:%d w l lw 2 t 'right'\nunset multiplot\n",
               turn ? "HIP_YAW" : "HIP_ROLL", csv.c_str(), turn ? 21 : 22, turn ? 32 : 33);
  std::fclose(f);
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    if (std::system(("gnuplot '" + gp + "'").c_str()) == 0)
      std::printf("  wrote %s/zmp_%s.png (and .csv, .gp)\n", dir.c_str(), name.c_str());
  } else {
    std::printf("  gnuplot not found: wrote %s; run `gnuplot %s` to make the PNG\n", gp.c_str(),
                gp.c_str());
  }
}

double rms(const std::vector<Sample>& v, bool body) {
  double sq = 0;
  for (const Sample& s : v)
    for (int a = 0; a < 2; ++a) sq += std::pow((body ? s.zm[a] : s.zl[a]) - s.zr[a], 2);
  return std::sqrt(sq / double(v.size()));
}

// Lateral (y, torso frame) displacement of each foot relative to the torso and the
// HIP_ROLL change of each leg over the single support of footstep i.
struct Ramp {
  double d_swing, d_support, roll_swing, roll_support, yaw_swing, yaw_support;
  double d_swing_step, d_support_step;  // same feet, over single + following double support
};
std::vector<std::pair<int, Ramp>> ramps(const std::vector<Sample>& v) {
  std::vector<std::pair<int, Ramp>> out;
  std::size_t k = 0;
  while (k < v.size()) {
    if (v[k].support < 0) { ++k; continue; }
    std::size_t e = k;
    while (e + 1 < v.size() && v[e + 1].support == v[k].support) ++e;
    if (e + 1 < v.size()) ++e;  // the touch-down sample closes the single support
    const int sup = v[k].support, sw = 1 - sup;
    auto y_torso = [&](std::size_t i, int side) {  // foot y in the torso frame
      const double dx = v[i].foot_pose[side].x - v[i].torso[0];
      const double dy = v[i].foot_pose[side].y - v[i].torso[1];
      return -std::sin(v[i].torso[2]) * dx + std::cos(v[i].torso[2]) * dy;
    };
    Ramp r{y_torso(e, sw) - y_torso(k, sw), y_torso(e, sup) - y_torso(k, sup),
           v[e].q[sw](fu::HIP_ROLL) - v[k].q[sw](fu::HIP_ROLL),
           v[e].q[sup](fu::HIP_ROLL) - v[k].q[sup](fu::HIP_ROLL),
           v[e].q[sw](fu::HIP_YAW) - v[k].q[sw](fu::HIP_YAW),
           v[e].q[sup](fu::HIP_YAW) - v[k].q[sup](fu::HIP_YAW), 0, 0};
    std::size_t n = e;  // start of the next single support (or the end)
    while (n + 1 < v.size() && v[n].support < 0) ++n;
    r.d_swing_step = y_torso(n, sw) - y_torso(k, sw);
    r.d_support_step = y_torso(n, sup) - y_torso(k, sup);
    out.emplace_back(sw, r);
    k = n;
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  // The default FUmanoid; the leg IK holds HIP_PITCH and FOOT_PITCH at 0 (thesis §5.1).
  const fu::RobotGeometry<double> geo;
  const Kinematics kin{fu::make_robot<double>(geo),
                       {fu::LegIk<double>(fu::Side::left, geo.dimensions, geo.leg_limits),
                        fu::LegIk<double>(fu::Side::right, geo.dimensions, geo.leg_limits)}};
  const Robot& robot = kin.robot;
  const double torso_z = fu::stance_height<double>();  // sole at z = 0
  legkit::BipedData<fu::LegChain, double> d0;
  const Q7 q0 = fu::nominal_stance<double>();
  const double z_c = torso_z + legkit::center_of_mass(robot, d0, q0, q0).z();
  std::printf("FUmanoid: mass %.3f kg, CoM height in the nominal stance z_c = %.4f m\n",
              robot.total_mass, z_c);

  zmp::PreviewConfig<double> cfg;
  cfg.dt_s = kDt_s;
  cfg.com_height_m = z_c;
  const auto pc = zmp::PreviewController<double>::create(cfg);
  if (!pc) return std::printf("%s\n", zmp::to_string(pc.error())), 1;
  std::printf("preview: N = %d, G_i = %.3f, G_x = [%.1f %.2f %.4f]\n", pc->horizon(),
              pc->gain_integral(), pc->gain_state()(0), pc->gain_state()(1), pc->gain_state()(2));

  const double half = fu::LegDimensions<double>{}.hip_offset_y;
  auto sideways = [&](double w) {  // walk left: left foot out by w, right foot follows
    return make_case("sideways", 10, [w](int, int, Placement p) {
      p.y += w;
      return p;
    });
  };
  auto turn = [&](double phi) {  // turn left in place about the stance mid-point
    return make_case("turn", 10, [phi, half](int k, int side, Placement) {
      const double a = phi * double(k / 2 + 1);  // both feet reach a after each pair
      const double r = side == 0 ? half : -half;
      return Placement{-r * std::sin(a), r * std::cos(a), a};
    });
  };
  const double w_plot = 0.04, phi_plot = 10.0 * kPi / 180.0;  // assumed mid-range values
  // Runs a case; the plotted one also goes to CSV and PNG. Empty on failure.
  auto run_case = [&](const Case& c, bool write, const char* title) {
    std::vector<Sample> v = run(c, *pc, kin, torso_z);
    if (write && !v.empty()) {
      write_csv(dir + "/zmp_" + c.name + ".csv", v);
      plot(dir, c.name, title, c.name == "turn");
    }
    return v;
  };

  // Sideways: relative to the torso, per single support and per whole step.
  std::printf("\nSideways walk (4 steps/s): lateral foot motion relative to the torso, "
              "steady steps, mean over leading and trailing steps\n"
              "   w [m] | SS window: swing  support  share | whole step: swing  support  share "
              "| HIP_ROLL per w [rad/m]: swing support | ZMP RMS LIPM / body [mm]\n");
  for (const double w : {0.02, 0.04, 0.06}) {
    const std::vector<Sample> v =
        run_case(sideways(w), w == w_plot, "FUmanoid sideways walk, 4 cm steps, 4 steps/s");
    if (v.empty()) return 1;
    const auto rs = ramps(v);
    double a[6] = {0, 0, 0, 0, 0, 0};
    int n = 0;
    for (std::size_t i = 2; i + 2 < rs.size(); ++i, ++n) {  // skip start and closing steps
      const Ramp& r = rs[i].second;
      a[0] += std::abs(r.d_swing), a[1] += std::abs(r.d_support);
      a[2] += std::abs(r.d_swing_step), a[3] += std::abs(r.d_support_step);
      a[4] += std::abs(r.roll_swing), a[5] += std::abs(r.roll_support);
    }
    for (double& x : a) x /= double(n);
    std::printf("   %.2f  |          %.3fw  %.3fw  %.3f |            %.3fw  %.3fw  %.3f |"
                "                   %6.3f  %6.3f | %.2f / %.2f\n",
                w, a[0] / w, a[1] / w, a[0] / (a[0] + a[1]), a[2] / w, a[3] / w,
                a[2] / (a[2] + a[3]), a[4] / w, a[5] / w, 1e3 * rms(v, false), 1e3 * rms(v, true));
  }
  std::printf("  (thesis §6.3.2: the swing leg takes 1/4 of the step width)\n");

  std::printf("\nTurn in place (4 steps/s): HIP_YAW change per single support, per turn angle "
              "phi\n   phi [deg] | swing leg  support leg | ZMP RMS LIPM / body [mm]\n");
  for (const double deg : {5.0, 10.0, 20.0}) {
    const double phi = deg * kPi / 180.0;
    const std::vector<Sample> v =
        run_case(turn(phi), phi == phi_plot, "FUmanoid turn in place, 10 deg per step, 4 steps/s");
    if (v.empty()) return 1;
    const auto rs = ramps(v);
    double ys = 0, yp = 0;
    int n = 0;
    for (std::size_t i = 2; i + 2 < rs.size(); ++i, ++n)
      ys += rs[i].second.yaw_swing, yp += rs[i].second.yaw_support;
    std::printf("   %5.1f     | %+.3f phi  %+.3f phi  | %.2f / %.2f\n", deg, ys / n / phi,
                yp / n / phi, 1e3 * rms(v, false), 1e3 * rms(v, true));
  }
  return 0;
}
