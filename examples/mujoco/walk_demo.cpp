// The README's main demo: the FUmanoid walks across the 6 m field in MuJoCo
// with the library's walker (legkit/gait/walker.hpp) at the thesis' top step
// of 72 mm and 4 steps/s, synchronised to its load cells, then stops; prints
// its speed and steps as it goes and what it reached.
//
//   walk_demo [--robot fumanoid|op3|g1] [--step MM] [--seed N] [--csv FILE] [--render DIR] [--stabilize]
//
// --stabilize: the recommended stabilisers (README, "Stabilisers and the push
// test": ankle strategy + capture-point stepping); on the G1 they replace its
// gyro feedback (robots/unitree_g1_walk.hpp).
//
// --render DIR: records the walk (examples/mujoco/sim/recorder.hpp) into
// DIR/walk_demo_ROBOT/*.png, DIR/walk_demo_ROBOT.mp4 and .webp.
#include "push_test.hpp"
#include "walk_runner.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

namespace sim = legkit::sim;
namespace gait = legkit::gait;

int main(int argc, char** argv) try {
  sim::WalkSetup s;
  double step_mm = 72.0;
  for (int i = 1; i < argc; ++i) {
    const auto arg = [&](const char* n) { return std::strcmp(argv[i], n) == 0 && i + 1 < argc; };
    if (arg("--robot")) {
      const char* r = argv[++i];
      s.robot = std::strcmp(r, "op3") == 0  ? sim::WalkRobot::op3
                : std::strcmp(r, "g1") == 0 ? sim::WalkRobot::g1
                                            : sim::WalkRobot::fumanoid;
    } else if (arg("--step")) {
      step_mm = std::atof(argv[++i]);
    } else if (arg("--seed")) {
      s.perturb.enabled = true;
      s.perturb.seed = static_cast<std::uint32_t>(std::atoi(argv[++i]));
    } else if (arg("--csv")) {
      s.csv_path = argv[++i];
    } else if (arg("--render")) {
      s.render.dir = argv[++i];
    } else if (std::strcmp(argv[i], "--stabilize") == 0) {
      s.stabilizer = sim::recommended_stabilizer();
    } else {
      std::fprintf(stderr, "usage: %s [--robot fumanoid|op3|g1] [--step MM] [--seed N] [--csv FILE] [--render DIR] [--stabilize]\n",
                   argv[0]);
      return 2;
    }
  }
  s.params = sim::walk_params(s.robot);
  if (!s.stabilizer) s.gyro = sim::gyro_feedback(s.robot);  // the G1's own stabiliser
  const double f = double(s.params.steps_per_s), v = step_mm / 1000.0 * f;
  // The behaviour: start, walk straight, stop at the far end line.
  double t_stop = -1.0;
  s.behaviour = [&](sim::WalkControl& w) {
    if (w.state == gait::WalkerState::standing && w.steps == 0) w.start = true;
    const bool arrived = w.odometry.x >= 6.0 - 0.15;  // the walker's own odometry, no ground truth
    w.command = legkit::WalkCommand<double>(arrived ? 0.0 : v, 0.0, 0.0);
    if (arrived && t_stop < 0.0) {
      w.stop = true;
      t_stop = w.time_s;
    }
  };
  s.start_x_m = -3.0;
  s.duration_s = 6.0 / v + 5.0;
  s.keep_log = true;
  s.render.name = std::string("walk_demo_") +
                  (s.robot == sim::WalkRobot::op3 ? "op3" : s.robot == sim::WalkRobot::g1 ? "g1" : "fumanoid");
  char caption[96];
  std::snprintf(caption, sizeof caption, "%s, legkit walker: %.0f mm steps, %.0f steps/s", sim::to_string(s.robot), step_mm, f);
  s.render.caption = caption;
  std::printf("legkit walk demo: %s in MuJoCo, the library's walker at %.0f steps/s, %.0f mm steps (theory %.1f cm/s)\n",
              sim::to_string(s.robot), f, step_mm, 100 * v);
  std::printf("  pipeline per 10 ms frame: fall check, load-cell contact, command at step boundaries (filtered, limited),\n"
              "  oscillators (pendulum sagittal, sine lift, LIPM sway), leg IK; steps synchronised to the impacts\n");
  if (s.gyro)
    std::printf("  (%s: no load cells, so open loop without synchronisation; gyro feedback into the hip roll)\n",
                sim::to_string(s.robot));
  std::printf("\n");
  const sim::WalkResult r = sim::run_walk(s);
  std::printf("   t [s]    x [m]   speed [cm/s]   steps   walker\n");
  double last_print = -1.0;
  std::size_t i0 = 0;
  int steps_seen = 0;
  for (std::size_t i = 0; i < r.log.size(); ++i) {
    const sim::WalkLogRow& row = r.log[i];
    if (i > 0 && row.swing != r.log[i - 1].swing) ++steps_seen;
    if (row.t - last_print < 2.0 - 1e-9 && i + 1 < r.log.size()) continue;
    const double dt = row.t - r.log[i0].t;
    const double speed = dt > 0 ? (row.torso.x() - r.log[i0].torso.x()) / dt : 0.0;
    std::printf("  %6.2f   %+6.2f   %12.1f   %5d   %s\n", row.t, row.torso.x(), 100 * speed, steps_seen,
                gait::to_string(row.state));
    last_print = row.t;
    i0 = i;
  }
  // Until the walker stood after the stop.
  double t_stand = r.end_time_s, x_stand = r.p_end.x();
  for (const sim::WalkLogRow& row : r.log)
    if (t_stop > 0.0 && row.t > t_stop && row.state == gait::WalkerState::standing) {
      t_stand = row.t;
      x_stand = row.torso.x();
      break;
    }
  const double walked = x_stand - r.p_start.x(), took = t_stand - r.walk_start_s;
  const double on_time = 100.0 * r.timing[static_cast<std::size_t>(gait::ImpactTiming::on_time)] / std::max(1, r.steps);
  const double late = 100.0 * r.timing[static_cast<std::size_t>(gait::ImpactTiming::late)] / std::max(1, r.steps);
  // A fall is either check's: the harness' (tilt, torso height) or the walker's own detector.
  const bool fell = r.fell || r.walker_fallen;
  std::printf("\nresult: %s%s\n", r.fell ? "FELL" : r.walker_fallen ? "FELL (the walker's fall detector)" : "no fall",
              r.left_field ? "; left the field, the run ended there" : "");
  std::printf("  walked %.2f m in %.1f s from start() to standing again: mean %.1f cm/s (%.0f %% of %.1f); %d steps\n",
              walked, took, 100 * walked / took, 100 * walked / took / v, 100 * v, r.steps);
  std::printf("  drift: %+.2f m sideways, %+.1f deg yaw; walker odometry says %.2f m\n", r.lateral_drift_m,
              r.yaw_drift_rad * 180.0 / 3.14159265358979323846, r.odometry.x);
  std::printf("  impacts (load cells): %.0f %% on time, %.0f %% late (waited for), mean |error| %.1f ms\n", on_time, late,
              1000 * r.impact_error_mean_abs_s);
  std::printf("  IK clamped in %d frames; rejected targets %d; real-time factor %.1f\n", r.ik_clamped_frames,
              r.rejected_targets, r.real_time_factor);
  if (!s.render.dir.empty()) std::printf("%s", sim::summary(r.render).c_str());
  return fell ? 1 : 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "walk_demo: %s\n", e.what());
  return 1;
}
