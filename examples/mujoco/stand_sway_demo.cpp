// The FUmanoid in MuJoCo: stand on the stance from the library's geometric
// leg IK, sway the CoM over the left foot, back, over the right foot, back
// (the IK again, every 10 ms frame), and print what happened: fall or not,
// CoM excursion, the load per foot measured by the load cells, real-time factor.
//
//   stand_sway_demo [--cycles N] [--period S] [--rate HZ] [--delay] [--csv FILE]
#include "fumanoid_poser.hpp"
#include "harness.hpp"
#include "pose_script.hpp"
#include "robots.hpp"
#include "support.hpp"

#include "legkit/sensors/foot_contact.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

namespace sim = legkit::sim;

int main(int argc, char** argv) try {
  int cycles = 2;
  double period_s = 3.0;
  sim::RunOptions opt;
  for (int i = 1; i < argc; ++i) {
    const auto arg = [&](const char* name) { return std::strcmp(argv[i], name) == 0 && i + 1 < argc; };
    if (arg("--cycles")) {
      cycles = std::atoi(argv[++i]);
    } else if (arg("--period")) {
      period_s = std::atof(argv[++i]);
    } else if (arg("--rate")) {
      opt.frame_rate_hz = std::atof(argv[++i]);
    } else if (arg("--csv")) {
      opt.csv_path = argv[++i];
    } else if (std::strcmp(argv[i], "--delay") == 0) {
      opt.command_delay_frame = true;
    } else {
      std::fprintf(stderr, "usage: %s [--cycles N] [--period S] [--rate HZ] [--delay] [--csv FILE]\n", argv[0]);
      return 2;
    }
  }
  const legkit::fumanoid::RobotGeometry<double> geometry{};
  sim::Simulation s(sim::fumanoid_description(geometry));
  sim::FumanoidPoser poser(geometry);
  s.reset(poser.stance());
  const double mass = legkit::fumanoid::total_mass(geometry);
  const double weight_N = mass * -s.model()->opt.gravity[2];
  const double a = geometry.dimensions.hip_offset_y;  // CoM over each sole's centre
  std::printf("legkit stand/sway demo: FUmanoid in MuJoCo %s, %d DoF, %.2f kg, physics %.0f Hz, control %.0f Hz%s\n",
              mj_versionString(), s.dof(), mass, 1.0 / s.timestep(), opt.frame_rate_hz,
              opt.command_delay_frame ? ", commands one frame late" : "");
  std::printf("stance from the geometric leg IK: soles %.3f m below the torso, CoM %.3f m above the ground\n",
              legkit::fumanoid::stance_height(geometry.dimensions), s.truth().p_World_com.z());
  std::printf("swaying the CoM %d times over each foot (feet at y = +/-%.0f mm), %.1f s per cycle\n\n", cycles,
              1000 * a, period_s);

  sim::PoseScript script(poser, sim::PoseScript::sway(a, period_s, cycles, 1.0));
  legkit::FootContactParams<double> contact_params;
  contact_params.cell_offset_N = s.load_cell_offsets_N();
  contact_params.threshold_fraction = 0.3;  // standing on both feet reads as both loaded
  legkit::FootContactDetector<double> contact(contact_params);
  double com_y_min = 1e9, com_y_max = -1e9, margin_min = 1e9;
  // Load per foot (cells, offsets removed) when the CoM target is at each extreme.
  std::array<std::array<double, 2>, 2> load_at_extreme{};  // [extreme: left, right][foot]
  std::array<int, 2> extreme_frames{0, 0};
  std::printf("   t [s]   CoM y [mm]   left foot [N]   right foot [N]   loaded (thesis §4.2.1 detector)\n");
  auto controller = [&](const sim::Frame& f) {
    const double l = sim::foot_load_N(f.sensors.left_foot, s.load_cell_offsets_N()[0]);
    const double r = sim::foot_load_N(f.sensors.right_foot, s.load_cell_offsets_N()[1]);
    const auto c = contact.update(f.time_s, f.sensors.left_foot, f.sensors.right_foot);
    com_y_min = std::min(com_y_min, f.truth.p_World_com.y());
    com_y_max = std::max(com_y_max, f.truth.p_World_com.y());
    if (f.time_s > 0.1) {
      const auto poly = sim::support_polygon(f.truth, geometry.dimensions.foot_length, geometry.dimensions.foot_width);
      margin_min = std::min(margin_min, sim::inside_margin(poly, f.truth.p_World_com.head<2>()));
    }
    const double target = script.at(f.time_s).com_y_m;
    if (std::abs(target) > 0.99 * a) {
      const std::size_t side = target > 0 ? 0 : 1;
      load_at_extreme[side][0] += l;
      load_at_extreme[side][1] += r;
      ++extreme_frames[side];
    }
    if (f.index % 50 == 0)
      std::printf("  %6.2f   %+9.1f   %13.1f   %14.1f   %s\n", f.time_s, 1000 * f.truth.p_World_com.y(), l, r,
                  c.loaded[0] && c.loaded[1] ? "both" : (c.loaded[0] ? "left" : (c.loaded[1] ? "right" : "none")));
    return script(f);
  };
  opt.duration_s = script.duration_s();
  const sim::RunReport report = sim::run(s, controller, opt);

  std::printf("\nresult: %s\n", report.fell ? "FELL" : "no fall");
  if (report.fell) std::printf("  fell at t = %.2f s\n", report.fall_time_s);
  std::printf("  CoM lateral excursion: %+.1f .. %+.1f mm (the soles' centres are at +/-%.0f mm)\n", 1000 * com_y_min,
              1000 * com_y_max, 1000 * a);
  std::printf("  CoM ground projection inside the support polygon throughout: %s (closest %.1f mm from its edge)\n",
              margin_min > 0 ? "yes" : "NO", 1000 * margin_min);
  for (std::size_t e = 0; e < 2; ++e) {
    if (extreme_frames[e] == 0) continue;
    const double l = load_at_extreme[e][0] / extreme_frames[e], r = load_at_extreme[e][1] / extreme_frames[e];
    std::printf("  CoM over the %s foot: load cells read left %.1f N (%.0f%%), right %.1f N (%.0f%%) of %.1f N\n",
                e == 0 ? "left " : "right", l, 100 * l / weight_N, r, 100 * r / weight_N, weight_N);
  }
  std::printf("  IK failures: %d; rejected targets: %d\n", script.ik_failures(), report.rejected_targets);
  std::printf("  real-time factor %.1f (%.1f s simulated in %.2f s)\n", report.real_time_factor, report.sim_time_s,
              report.wall_time_s);
  if (!opt.csv_path.empty()) std::printf("  log: %s\n", opt.csv_path.c_str());
  return report.fell ? 1 : 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "stand_sway_demo: %s\n", e.what());
  return 1;
}
