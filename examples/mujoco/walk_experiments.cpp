// The walker's experiments in MuJoCo, measured as the thesis measured its
// robot (§8): the straight walk over the 6 m field at step lengths up to and
// beyond the thesis' 72 mm, omnidirectional walking and a closed square,
// start-walk-stop cycles, step synchronisation under a bus delay and slower
// or faster servos, the weight-shift policies compared, and the OP3 with the
// same walker. Prints the tables (Markdown), writes CSV and gnuplot PNGs.
//
//   walk_experiments [--runs N] [--quick] [--only NAME] [--out DIR] [--readme FILE]
//   walk_experiments --render DIR [--out DIR]
//
// --runs: runs per table row (default 10, the thesis' count); --quick: 2 runs
// and shorter omniwalk phases; --only: straight, shift, omni, square,
// startstop, sync, op3 or plots; --out: where the CSV, .gp and PNG files go
// (default docs/img); --readme: replace the block between the markers
// <!-- walk_experiments:begin --> and <!-- walk_experiments:end --> in FILE
// with the tables printed (only with every experiment and the full run count).
// --render: instead of the tables, records the scenes of render_scenes()
// (sim/recorder.hpp): PNG frames, MP4 and WebP per scene into DIR, the
// README's animation and strip of stills into --out.
#include "report.hpp"
#include "walk_runner.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace sim = legkit::sim;
using sim::Report;
using sim::Stats;
using sim::replace_block;
namespace gait = legkit::gait;
using legkit::WalkCommand;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi / 180.0;

struct Options {
  int runs = 10;
  bool quick = false;
  std::string only;
  std::string out = "docs/img";
  std::string readme;
  std::string render;
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

/// The straight walk of thesis §8: from the end line (x = −3 m) of the 6 m
/// field to the other (x = +3 m) at a fixed step length, 4 steps/s.
sim::WalkSetup straight_setup(sim::WalkRobot robot, double step_m, std::uint32_t seed) {
  sim::WalkSetup s;
  s.robot = robot;
  s.params = sim::walk_params(robot);
  s.behaviour = sim::constant_walk(WalkCommand<double>(step_m * double(s.params.steps_per_s), 0.0, 0.0));
  s.start_x_m = -3.0;
  s.finish_x_m = 3.0;
  s.duration_s = 6.0 / (step_m * double(s.params.steps_per_s)) * 1.6 + 5.0;
  s.perturb.enabled = true;
  s.perturb.seed = seed;
  return s;
}

struct RowStats {
  int runs = 0, falls = 0, finished = 0, left = 0, steps = 0, on_time = 0, late = 0, early = 0, missed = 0;
  Stats distance, time, speed, cruise, lateral, yaw, error;
  void add(const sim::WalkResult& r) {
    ++runs;
    falls += r.fell;
    finished += r.finished;
    left += r.left_field;
    distance.add(r.distance_m);
    time.add((r.fell ? r.fall_time_s : r.end_time_s) - r.walk_start_s);
    speed.add(r.mean_speed_m_s);
    cruise.add(r.cruise_speed_m_s);
    lateral.add(r.lateral_drift_m);
    yaw.add(r.yaw_drift_rad / deg);
    error.add(r.impact_error_mean_abs_s * 1000.0);
    steps += r.steps;
    on_time += r.timing[static_cast<std::size_t>(gait::ImpactTiming::on_time)];
    late += r.timing[static_cast<std::size_t>(gait::ImpactTiming::late)];
    early += r.timing[static_cast<std::size_t>(gait::ImpactTiming::early)];
    missed += r.timing[static_cast<std::size_t>(gait::ImpactTiming::missed)];
  }
};

void straight(Report& rep, const Options& o, sim::WalkRobot robot, const std::vector<double>& steps_mm) {
  rep.line("| step | runs | falls | reached 6 m | distance, mean (min) | time | mean speed (min–max) | cruise speed | lateral drift, mean abs (max) | yaw drift, mean abs (max) | impacts on time / late |");
  rep.line("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
  for (const double mm : steps_mm) {
    RowStats st;
    for (int r = 0; r < o.runs; ++r) st.add(sim::run_walk(straight_setup(robot, mm / 1000.0, 1000 + std::uint32_t(r))));
    const double theory = mm / 1000.0 * 4.0;
    rep.line("| " + fmt("%.0f mm", mm) + " | " + std::to_string(st.runs) + " | " + std::to_string(st.falls) + " | " +
             std::to_string(st.finished) + " | " + fmt("%.2f m", st.distance.mean()) + fmt(" (%.2f)", st.distance.min()) +
             " | " + fmt("%.1f s", st.time.mean()) + " | " + fmt("%.1f cm/s", 100 * st.speed.mean()) +
             fmt(" (%.1f–", 100 * st.speed.min()) + fmt("%.1f)", 100 * st.speed.max()) +
             fmt(", %.0f %% of ", 100 * st.speed.mean() / theory) + fmt("%.1f", 100 * theory) + " | " +
             fmt("%.1f cm/s", 100 * st.cruise.mean()) + " | " + fmt("%.2f m", st.lateral.mean_abs()) +
             fmt(" (%.2f)", st.lateral.max_abs()) + " | " + fmt("%.1f°", st.yaw.mean_abs()) +
             fmt(" (%.1f°)", st.yaw.max_abs()) + " | " + fmt("%.0f %%", 100.0 * st.on_time / std::max(1, st.steps)) +
             fmt(" / %.0f %%", 100.0 * st.late / std::max(1, st.steps)) + " |");
  }
}

void weight_shift(Report& rep, const Options& o) {
  rep.line("| weight shift | step | runs | falls | reached 6 m | mean speed | impacts on time / late / missed | impact error |");
  rep.line("|---|---:|---:|---:|---:|---:|---:|---:|");
  struct Case {
    const char* name;
    sim::WeightShiftKind kind;
    double amplitude, gain;
  };
  const Case cases[] = {{"LIPM sway (default)", sim::WeightShiftKind::lipm, 0.0, 1.0},
                        {"LIPM sway ×2", sim::WeightShiftKind::lipm, 0.0, 2.0},
                        {"sine sway 5 mm", sim::WeightShiftKind::sine, 0.005, 1.0},
                        {"sine sway 15 mm", sim::WeightShiftKind::sine, 0.015, 1.0},
                        {"none (rocking from the lift alone)", sim::WeightShiftKind::lipm, 0.0, 0.0}};
  for (const Case& c : cases)
    for (const double mm : {72.0, 90.0}) {
      RowStats st;
      for (int r = 0; r < o.runs; ++r) {
        sim::WalkSetup s = straight_setup(sim::WalkRobot::fumanoid, mm / 1000.0, 1000 + std::uint32_t(r));
        s.weight_shift = c.kind;
        s.sine_sway_m = c.amplitude;
        s.lipm_gain = c.gain;
        st.add(sim::run_walk(s));
      }
      rep.line(std::string("| ") + c.name + " | " + fmt("%.0f mm", mm) + " | " + std::to_string(st.runs) + " | " +
               std::to_string(st.falls) + " | " + std::to_string(st.finished) + " | " +
               fmt("%.1f cm/s", 100 * st.speed.mean()) + " | " + fmt("%.0f %%", 100.0 * st.on_time / std::max(1, st.steps)) +
               fmt(" / %.0f %%", 100.0 * st.late / std::max(1, st.steps)) +
               fmt(" / %.0f %%", 100.0 * st.missed / std::max(1, st.steps)) + " | " + fmt("%.1f ms", st.error.mean()) + " |");
    }
}

void omni(Report& rep, const Options& o) {
  rep.line("| command (vx, vy, ωz) | runs | falls | achieved (vx, vy, ωz), mean | of the command | yaw change, mean | torso displacement, mean |");
  rep.line("|---|---:|---:|---:|---:|---:|---:|");
  const double T = o.quick ? 6.0 : 12.0;
  const WalkCommand<double> cmds[] = {{0, 0.1, 0}, {0, -0.1, 0}, {0, 0, 0.6}, {0, 0, -0.6}, {0.15, 0.05, 0.3}, {-0.1, 0, 0}};
  for (const auto& c : cmds) {
    int falls = 0;
    Stats vx, vy, wz, yaw_change, moved;
    for (int r = 0; r < std::max(2, o.runs / 3); ++r) {
      sim::WalkSetup s;
      s.params = sim::walk_params(s.robot);
      s.behaviour = sim::constant_walk(c);
      s.duration_s = T;
      s.perturb.enabled = true;
      s.perturb.seed = 2000 + std::uint32_t(r);
      s.perturb.yaw_deg = 0.0;
      s.keep_log = true;
      const sim::WalkResult res = sim::run_walk(s);
      falls += res.fell;
      yaw_change.add(res.yaw_drift_rad / deg);
      moved.add((res.p_end - res.p_start).head<2>().norm());
      // Velocities over the second half (filter and slow start done), in the
      // torso frame at each sample: heading-relative finite differences.
      const auto& L = res.log;
      const std::size_t a = L.size() / 2, b = L.size() - 1;
      if (b <= a) continue;
      double yaw_sum = 0, dx = 0, dy = 0;
      for (std::size_t i = a; i < b; ++i) {
        const Eigen::Vector3d dp = L[i + 1].torso - L[i].torso;
        const double yaw = std::atan2(L[i].torso_R(1, 0), L[i].torso_R(0, 0));
        const double yaw1 = std::atan2(L[i + 1].torso_R(1, 0), L[i + 1].torso_R(0, 0));
        yaw_sum += std::remainder(yaw1 - yaw, 2 * pi);
        dx += std::cos(yaw) * dp.x() + std::sin(yaw) * dp.y();
        dy += -std::sin(yaw) * dp.x() + std::cos(yaw) * dp.y();
      }
      const double dt = L[b].t - L[a].t;
      vx.add(dx / dt);
      vy.add(dy / dt);
      wz.add(yaw_sum / dt);
    }
    const auto ratio = [](double got, double want) {
      return std::abs(want) > 1e-9 ? fmt("%.0f %%", 100 * got / want) : std::string("—");
    };
    rep.line(fmt("| (%.2f", c(0)) + fmt(", %.2f", c(1)) + fmt(", %.2f)", c(2)) + " | " + std::to_string(vx.v.size()) +
             " | " + std::to_string(falls) + " | " + fmt("(%.3f", vx.mean()) + fmt(", %.3f", vy.mean()) +
             fmt(", %.3f)", wz.mean()) + " | " + ratio(vx.mean(), c(0)) + ", " + ratio(vy.mean(), c(1)) + ", " +
             ratio(wz.mean(), c(2)) + " | " + (c(2) == 0.0 ? fmt("%+.0f°", yaw_change.mean()) : std::string("(turning)")) +
             " | " + fmt("%.2f m", moved.mean()) + " |");
  }
}

void square(Report& rep, const Options& o) {
  rep.line("| pattern | runs | falls | final position error, mean (max) | final yaw error, mean (max) | odometry's own end error |");
  rep.line("|---|---:|---:|---:|---:|---:|");
  for (const bool turning : {true, false}) {
    int falls = 0;
    Stats pos, yaw, odo;
    for (int r = 0; r < std::max(2, o.runs / 2); ++r) {
      sim::WalkSetup s;
      s.params = sim::walk_params(s.robot);
      s.perturb.enabled = true;
      s.perturb.seed = 3000 + std::uint32_t(r);
      s.perturb.yaw_deg = 0.0;
      s.duration_s = 90.0;
      // A behaviour on the walker's odometry only (no ground truth): to the
      // corners (1, 0), (1, 1), (0, 1), (0, 0) of the start frame, either
      // facing each leg (turning 90° in place at each corner) or always facing
      // +x (forward, sideways, backward, sideways legs), then stop.
      const std::array<Eigen::Vector2d, 4> corners{Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 1),
                                                   Eigen::Vector2d(0, 0)};
      int leg = 0;
      bool turned = !turning;
      s.behaviour = [&, turning](sim::WalkControl& w) {
        if (w.state == gait::WalkerState::standing && w.steps == 0) {
          w.start = true;
          return;
        }
        if (leg >= 4 && turned) {
          w.command = WalkCommand<double>::Zero();
          w.stop = true;
          return;
        }
        const gait::Odometry<double>& o = w.odometry;
        const double heading = turning ? leg * pi / 2 : 0.0;
        const double yaw_err = std::remainder(heading - o.yaw, 2 * pi);
        if (!turned) {  // turn in place to the leg's heading first
          w.command = WalkCommand<double>(0, 0, std::clamp(1.5 * yaw_err, -0.6, 0.6));
          if (std::abs(yaw_err) < 0.02) turned = true;
          return;
        }
        if (leg >= 4) return;
        const Eigen::Vector2d e = corners[std::size_t(leg)] - Eigen::Vector2d(o.x, o.y);
        const double c = std::cos(o.yaw), sn = std::sin(o.yaw);
        const Eigen::Vector2d e_torso(c * e.x() + sn * e.y(), -sn * e.x() + c * e.y());
        const double d = e.norm(), v = std::clamp(0.8 * d, 0.03, 0.2) / std::max(d, 1e-9);
        w.command = WalkCommand<double>(std::clamp(v * e_torso.x(), -0.15, 0.2), std::clamp(v * e_torso.y(), -0.1, 0.1),
                                        std::clamp(1.5 * yaw_err, -0.3, 0.3));
        if (d < 0.01) {
          ++leg;  // after the fourth corner: turn back to the start heading (4 · 90°), then stop
          turned = !turning;
        }
      };
      const sim::WalkResult res = sim::run_walk(s);
      falls += res.fell;
      pos.add((res.p_end - res.p_start).head<2>().norm());
      yaw.add(std::remainder(res.yaw_end - res.yaw_start, 2 * pi) / deg);
      odo.add(std::hypot(res.odometry.x, res.odometry.y));
    }
    rep.line(std::string("| 1 m square, ") + (turning ? "turning 90° at each corner" : "sideways and backwards legs") +
             " | " + std::to_string(pos.v.size()) + " | " + std::to_string(falls) + " | " + fmt("%.2f m", pos.mean()) +
             fmt(" (%.2f)", pos.max()) + " | " + fmt("%.1f°", yaw.mean_abs()) + fmt(" (%.1f°)", yaw.max_abs()) + " | " +
             fmt("%.3f m", odo.mean()) + " |");
  }
}

void start_stop(Report& rep, const Options& o) {
  const int cycles = o.quick ? 5 : 20;
  sim::WalkSetup s;
  s.params = sim::walk_params(s.robot);
  s.perturb.enabled = true;
  s.perturb.seed = 4000;
  int cycle = 0, started = 0;
  double t_cycle = 0.0;
  std::vector<double> stop_times;
  bool walking = false;
  s.behaviour = [&](sim::WalkControl& w) {
    if (w.state == gait::WalkerState::standing) {
      if (walking) {  // stood after a stop
        walking = false;
        ++cycle;
        t_cycle = w.time_s;
      }
      if (cycle >= cycles && w.time_s - t_cycle > 2.0) w.end_run = true;  // the last one at rest too
      if (cycle < cycles && w.time_s - t_cycle > 1.0) {
        w.start = true;
        ++started;
        walking = true;
        t_cycle = w.time_s;
      }
      return;
    }
    w.command = WalkCommand<double>(0.2 * ((cycle % 3) + 1) / 3.0, 0.03 * ((cycle % 2) ? 1 : -1), 0.2 * ((cycle % 5) - 2));
    if (walking && w.time_s - t_cycle > 2.5 && (stop_times.empty() || stop_times.back() < t_cycle)) {
      w.stop = true;
      stop_times.push_back(w.time_s);
    }
  };
  s.duration_s = cycles * 8.0 + 3.0;  // at most: the behaviour ends the run
  s.stop_at_field_edge = false;
  s.keep_log = true;
  const sim::WalkResult res = sim::run_walk(s);
  // After each stop request: when the walker stood (double support), and when
  // the torso came to rest (under 1 cm/s for the rest of the pause).
  Stats to_stand, to_still;
  const auto speed = [&](std::size_t i) {
    return (res.log[i].torso - res.log[i - 1].torso).head<2>().norm() / (res.log[i].t - res.log[i - 1].t);
  };
  for (const double ts : stop_times) {
    std::size_t i = 1;
    while (i < res.log.size() && res.log[i].t < ts) ++i;
    while (i < res.log.size() && res.log[i].state != gait::WalkerState::standing) ++i;
    if (i >= res.log.size()) continue;
    to_stand.add((res.log[i].t - ts) * double(s.params.steps_per_s));
    std::size_t still = i;
    for (std::size_t k = i; k < res.log.size() && res.log[k].state == gait::WalkerState::standing; ++k)
      if (speed(k) > 0.01) still = k + 1;
    if (still < res.log.size()) to_still.add((res.log[still].t - ts) * double(s.params.steps_per_s));
  }
  rep.line("| cycles | falls | stop request → standing, steps: mean (max) | → torso at rest (< 1 cm/s), steps: mean (max) |");
  rep.line("|---:|---:|---:|---:|");
  rep.line("| " + std::to_string(to_stand.v.size()) + " of " + std::to_string(started) + " | " + std::to_string(res.fell) +
           " | " + fmt("%.2f", to_stand.mean()) + fmt(" (%.2f)", to_stand.max()) + " | " + fmt("%.2f", to_still.mean()) +
           fmt(" (%.2f)", to_still.max()) + " |");
}

void drift(Report& rep, const Options& o) {
  rep.line("| servos off by −1, 0 or +1 tick | runs | falls | yaw drift over 6 m, mean abs (max) | lateral drift, mean abs (max) |");
  rep.line("|---|---:|---:|---:|---:|");
  struct Group {
    const char* name;
    std::vector<int> joints;
  };
  const Group groups[] = {{"none", {-1}},
                          {"hip yaw", {0, 7}},
                          {"hip roll", {1, 8}},
                          {"hip pitch", {2, 9}},
                          {"knees (both parallelograms)", {3, 4, 10, 11}},
                          {"foot pitch", {5, 12}},
                          {"foot roll", {6, 13}},
                          {"all 21", {}}};
  for (const Group& g : groups) {
    int falls = 0;
    Stats yaw, lat;
    for (int r = 0; r < o.runs; ++r) {
      sim::WalkSetup s = straight_setup(sim::WalkRobot::fumanoid, 0.072, 1000 + std::uint32_t(r));
      s.perturb.friction_rel = 0.0;
      s.perturb.yaw_deg = 0.0;
      s.perturb.offset_joints = g.joints;
      const sim::WalkResult res = sim::run_walk(s);
      falls += res.fell;
      yaw.add(res.yaw_drift_rad / deg);
      lat.add(res.lateral_drift_m);
    }
    rep.line(std::string("| ") + g.name + " | " + std::to_string(o.runs) + " | " + std::to_string(falls) + " | " +
             fmt("%.1f°", yaw.mean_abs()) + fmt(" (%.1f°)", yaw.max_abs()) + " | " + fmt("%.2f m", lat.mean_abs()) +
             fmt(" (%.2f)", lat.max_abs()) + " |");
  }
}

void sync(Report& rep, const Options& o) {
  rep.line("| condition | runs | falls | reached 6 m | mean speed | impacts on time / late / missed | impact error, mean (max) |");
  rep.line("|---|---:|---:|---:|---:|---:|---:|");
  struct Case {
    const char* name;
    bool delay;
    double servo;
    bool sync;
  };
  const Case cases[] = {{"nominal", false, 1.0, true},
                        {"commands one frame late", true, 1.0, true},
                        {"servos 10 % slower", false, 0.9, true},
                        {"servos 10 % faster", false, 1.1, true},
                        {"one frame late and 10 % slower", true, 0.9, true},
                        {"no synchronisation (open-loop timing)", false, 1.0, false}};
  for (const Case& c : cases) {
    RowStats st;
    Stats emax;
    for (int r = 0; r < o.runs; ++r) {
      sim::WalkSetup s = straight_setup(sim::WalkRobot::fumanoid, 0.072, 5000 + std::uint32_t(r));
      s.command_delay = c.delay;
      s.servo_speed_scale = c.servo;
      s.params.synchronise = c.sync;
      const sim::WalkResult res = sim::run_walk(s);
      st.add(res);
      emax.add(res.impact_error_max_abs_s * 1000);
    }
    rep.line(std::string("| ") + c.name + " | " + std::to_string(st.runs) + " | " + std::to_string(st.falls) + " | " +
             std::to_string(st.finished) + " | " + fmt("%.1f cm/s", 100 * st.speed.mean()) + " | " +
             (c.sync ? fmt("%.0f %%", 100.0 * st.on_time / std::max(1, st.steps)) +
                           fmt(" / %.0f %%", 100.0 * st.late / std::max(1, st.steps)) +
                           fmt(" / %.0f %%", 100.0 * st.missed / std::max(1, st.steps))
                     : std::string("—")) +
             " | " + (c.sync ? fmt("%.1f ms", st.error.mean()) + fmt(" (%.0f ms)", emax.max()) : std::string("—")) + " |");
  }
}

// ---- plots ---------------------------------------------------------------------

bool gnuplot(const std::string& gp) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    std::printf("  gnuplot not found: wrote %s\n", gp.c_str());
    return false;
  }
  return std::system(("gnuplot '" + gp + "'").c_str()) == 0;
}

void plots(Report& rep, const Options& o) {
  sim::WalkSetup s = straight_setup(sim::WalkRobot::fumanoid, 0.072, 1000);
  s.keep_log = true;
  s.finish_x_m = -1.0;  // 2 m are enough for the plots
  const sim::WalkResult res = sim::run_walk(s);
  const std::string csv = o.out + "/walk_fumanoid_72mm.csv";
  std::ofstream f(csv);
  f << "t,com_x,com_y,l_x,l_y,r_x,r_y,l_contact,r_contact,l_cop_x,l_cop_y,r_cop_x,r_cop_y,swing,u";
  const char* joints[] = {"l_hip_roll", "l_knee_top", "l_knee_bottom", "l_foot_roll"};
  const int idx[] = {1, 3, 4, 6};
  for (const char* j : joints) f << "," << j << "_target," << j;
  f << "\n";
  for (const sim::WalkLogRow& r : res.log) {
    f << r.t << "," << r.com.x() << "," << r.com.y() << "," << r.sole[0].x() << "," << r.sole[0].y() << ","
      << r.sole[1].x() << "," << r.sole[1].y() << "," << r.contact[0] << "," << r.contact[1];
    for (std::size_t k = 0; k < 2; ++k) {
      if (r.cop_world[k]) {
        f << "," << r.cop_world[k]->x() << "," << r.cop_world[k]->y();
      } else {
        f << ",NaN,NaN";
      }
    }
    f << "," << r.swing << "," << r.step_progress;
    for (int j : idx) f << "," << r.q_target[std::size_t(j)] << "," << r.q[std::size_t(j)];
    f << "\n";
  }
  f.close();
  // Footprints: each foot's sole at the middle of each contact phase.
  const std::string prints = o.out + "/walk_fumanoid_72mm_soles.csv";
  std::ofstream fp(prints);
  fp << "foot,t,x,y\n";
  for (std::size_t k = 0; k < 2; ++k) {
    std::size_t begin = 0;
    for (std::size_t i = 1; i <= res.log.size(); ++i) {
      const bool c = i < res.log.size() && res.log[i].contact[k];
      if (c && !res.log[i - 1].contact[k]) begin = i;
      if (!c && i > 0 && res.log[i - 1].contact[k] && i - begin > 5) {
        const sim::WalkLogRow& m = res.log[(begin + i) / 2];
        fp << k << "," << m.t << "," << m.sole[k].x() << "," << m.sole[k].y() << "\n";
      }
    }
  }
  fp.close();
  // A window of a few steps in mid-walk.
  const double t0 = 4.0, t1 = 5.5;
  const std::string gp = o.out + "/walk_fumanoid_72mm.gp";
  const std::string in_window = "($2>" + std::to_string(t0) + "&&$2<" + std::to_string(t1) + ")";
  std::ofstream g(gp);
  g << "set datafile separator ','\nset terminal pngcairo size 1000,420 font ',10' noenhanced\nset key outside right\n";
  g << "set output '" << o.out << "/walk_ground_plane.png'\n";
  g << "set title 'FUmanoid, 72 mm steps at 4 steps/s in MuJoCo: CoM and footprints (13 x 8 cm soles), first 1.5 m'\n";
  g << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\nset xrange [-3.1:-1.5]\nset yrange [-0.25:0.15]\n";
  g << "plot '" << prints << "' using ($1==0?$3:NaN):4:(0.065):(0.04) with boxxyerror fs empty lc rgb '#3070b0' title 'left sole',"
    << " '' using ($1==1?$3:NaN):4:(0.065):(0.04) with boxxyerror fs empty lc rgb '#c07020' title 'right sole',"
    << " '" << csv << "' using 2:3 with lines lw 2 lc rgb '#8000a0' title 'CoM'\n";
  g << "set output '" << o.out << "/walk_cop.png'\n";
  g << "set title 'Load-cell centre of pressure inside the support soles, " << t1 - t0 << " s of walking (6 steps)'\n";
  g << "set autoscale\nset size ratio -1\nset xrange [*:*]\nset yrange [*:*]\n";
  g << "plot '" << prints << "' using (" << in_window << "&&$1==0?$3:NaN):4:(0.065):(0.04) with boxxyerror fs empty lc rgb '#3070b0' title 'left sole',"
    << " '' using (" << in_window << "&&$1==1?$3:NaN):4:(0.065):(0.04) with boxxyerror fs empty lc rgb '#c07020' title 'right sole',"
    << " '" << csv << "' using ($1>" << t0 << "&&$1<" << t1 << "?$10:NaN):11 with points pt 7 ps 0.4 lc rgb '#3070b0' title 'CoP left',"
    << " '' using ($1>" << t0 << "&&$1<" << t1 << "?$12:NaN):13 with points pt 7 ps 0.4 lc rgb '#c07020' title 'CoP right',"
    << " '' using ($1>" << t0 << "&&$1<" << t1 << "?$2:NaN):3 with lines lw 2 lc rgb '#8000a0' title 'CoM'\n";
  g << "set output '" << o.out << "/walk_joints.png'\nset title 'Left leg joints over six steps: target (dashed) and measured'\n";
  g << "set size noratio\nset autoscale\nset xrange [" << t0 << ":" << t1 << "]\nset xlabel 't [s]'\nset ylabel 'rad'\n";
  g << "plot";
  for (int j = 0; j < 4; ++j)
    g << (j ? "," : "") << " '" << csv << "' using 1:" << 16 + 2 * j << " with lines dt 2 lc " << j + 1 << " notitle, '' using 1:"
      << 17 + 2 * j << " with lines lw 2 lc " << j + 1 << " title '" << joints[j] << "'";
  g << "\n";
  g.close();
  const bool ok = gnuplot(gp);
  rep.line(std::string("Plots: ") + (ok ? "written" : "not drawn (no gnuplot)") + " from " + std::to_string(res.log.size()) +
           " frames of a 72 mm walk (seed 1000).");
}

// ---- rendering (issue 15) ----------------------------------------------------

struct Scene {
  std::string name, caption;
  sim::WalkSetup setup;
};

sim::WalkSetup walk_for(sim::WalkRobot robot, const WalkCommand<double>& c, double seconds) {
  sim::WalkSetup s;
  s.robot = robot;
  s.params = sim::walk_params(robot);
  s.behaviour = sim::constant_walk(c);
  s.duration_s = seconds;
  s.perturb.enabled = true;
  s.perturb.seed = 1000;
  s.perturb.yaw_deg = 0.0;
  s.gyro = sim::gyro_feedback(robot);  // the G1's stabiliser; none for the others
  return s;
}

/// What --render records. Scenes of other programs (the push with the
/// stabilisers on and off, the kick) set WalkSetup::render the same way.
std::vector<Scene> render_scenes() {
  std::vector<Scene> scenes;
  {  // the thesis' top step, 2 m from x = −1 m (over the centre circle)
    sim::WalkSetup s = straight_setup(sim::WalkRobot::fumanoid, 0.072, 1000);
    s.start_x_m = -1.0;
    s.finish_x_m = 1.0;
    s.render.animation_width = 480;  // the README's animation
    scenes.push_back({"fumanoid_forward", "FUmanoid: 72 mm steps, 4 steps/s (thesis sec. 8)", s});
  }
  scenes.push_back({"fumanoid_sideways", "FUmanoid: sideways, 0.1 m/s",
                    walk_for(sim::WalkRobot::fumanoid, WalkCommand<double>(0.0, 0.1, 0.0), 7.0)});
  scenes.push_back({"fumanoid_turning", "FUmanoid: turning in place, 0.6 rad/s",
                    walk_for(sim::WalkRobot::fumanoid, WalkCommand<double>(0.0, 0.0, 0.6), 8.0)});
  {
    sim::WalkSetup s = straight_setup(sim::WalkRobot::op3, 0.072, 1000);
    s.start_x_m = -1.0;
    s.finish_x_m = 1.0;
    scenes.push_back({"op3_forward", "ROBOTIS OP3, same walker: 72 mm steps", s});
  }
  {  // The G1 on the same walker with its gyro feedback (README, porting, step 6): 5 cm steps for 14 s.
    sim::WalkSetup s = walk_for(sim::WalkRobot::g1, WalkCommand<double>(0.05 * 1.39, 0.0, 0.0), 14.0);  // 1.39: its steps/s
    s.start_x_m = -0.5;
    scenes.push_back({"g1_forward", "Unitree G1: 5 cm steps at 1.39 steps/s, gyro feedback", s});
  }
  return scenes;
}

/// The time of a mid-swing frame (step progress nearest 0.5, walking) after t0.
double mid_swing(const sim::WalkResult& r, double t0) {
  double best = t0, err = 1e9;
  for (const sim::WalkLogRow& row : r.log)
    if (row.t >= t0 && row.t < t0 + 0.5 && row.state == gait::WalkerState::walking &&
        std::abs(row.step_progress - 0.5) < err) {
      err = std::abs(row.step_progress - 0.5);
      best = row.t;
    }
  return best;
}

int render(Report& rep, const Options& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(o.out, ec);
  rep.line("Recordings in " + o.render + " (" + std::to_string(render_scenes().size()) + " scenes):");
  struct Still {
    std::string png, label;
  };
  std::vector<Still> stills;
  int failures = 0;
  for (Scene& sc : render_scenes()) {
    sc.setup.keep_log = true;
    sc.setup.render.dir = o.render;
    sc.setup.render.name = sc.name;
    sc.setup.render.caption = sc.caption;
    const sim::WalkResult r = sim::run_walk(sc.setup);
    rep.line("* " + sc.name + fmt(": %.1f s simulated", r.end_time_s) + (r.fell ? ", FELL" : ", no fall") +
             fmt(", %.2f m", (r.p_end - r.p_start).head<2>().norm()) + fmt(", yaw %+.0f°", r.yaw_drift_rad / deg));
    std::printf("%s", sim::summary(r.render).c_str());
    if (r.render.status != sim::RenderStatus::ok) {
      ++failures;
      continue;
    }
    const auto still = [&](double t, const std::string& label) {
      if (const sim::RenderedFrame* f = r.render.nearest(t); f && !f->png.empty()) stills.push_back({f->png, label});
    };
    const auto readme_animation = [&] {
      if (r.render.animation.empty()) return;
      const fs::path to = fs::path(o.out) / ("walk_" + sc.name + fs::path(r.render.animation).extension().string());
      fs::copy_file(r.render.animation, to, fs::copy_options::overwrite_existing, ec);
      rep.line("  README animation: " + to.string() + (ec ? " NOT copied: " + ec.message() : std::string()));
    };
    if (sc.name == "fumanoid_forward") {
      still(sc.setup.settle_s, "start");
      still(mid_swing(r, 4.0), "mid-swing");
      readme_animation();
    } else if (sc.name == "fumanoid_sideways") {
      still(mid_swing(r, 4.0), "sideways");
    } else if (sc.name == "op3_forward") {
      still(mid_swing(r, 4.0), "OP3");
    } else if (sc.name == "g1_forward") {
      still(mid_swing(r, 4.0), "G1");
      readme_animation();
    }
  }
  // The README's strip: the stills side by side, each 400 px wide.
  std::vector<sim::Image> images;
  std::string labels;
  for (const Still& s : stills)
    if (const auto im = sim::read_png(s.png)) {
      images.push_back(sim::resize(*im, 400, im->height * 400 / im->width));
      labels += (labels.empty() ? "" : ", ") + s.label;
    }
  const std::string strip = (fs::path(o.out) / "walk_strip.png").string();
  if (!images.empty() && sim::write_png(strip, sim::side_by_side(images, 6))) {
    rep.line("README strip: " + strip + " (" + labels + ")");
  } else {
    rep.line("README strip: not written");
    ++failures;
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const auto arg = [&](const char* n) { return std::strcmp(argv[i], n) == 0 && i + 1 < argc; };
    if (arg("--runs")) {
      o.runs = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--quick") == 0) {
      o.quick = true;
      o.runs = 2;
    } else if (arg("--only")) {
      o.only = argv[++i];
    } else if (arg("--out")) {
      o.out = argv[++i];
    } else if (arg("--readme")) {
      o.readme = argv[++i];
    } else if (arg("--render")) {
      o.render = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--runs N] [--quick] [--only NAME] [--out DIR] [--readme FILE]\n"
                           "       %s --render DIR [--out DIR]\n", argv[0], argv[0]);
      return 2;
    }
  }
  if (!o.render.empty()) {
    Report rep;
    return render(rep, o);
  }
  const auto want = [&](const char* n) { return o.only.empty() || o.only == n; };
  Report rep;
  const auto heading = [&](const std::string& h, const std::string& what) {
    rep.line();
    rep.line("#### " + h);
    rep.line();
    if (!what.empty()) {
      rep.line(what);
      rep.line();
    }
  };
  rep.line("Regenerated by `build/release/examples/mujoco/walk_experiments" + (o.runs == 10 ? std::string() : " --runs " + std::to_string(o.runs)) +
           "`; " + std::to_string(o.runs) + " runs per row unless stated, seeds 1000 + run (straight), 5000 + run (sync); "
           "every run perturbed: servo zero offsets of −1, 0 or +1 tick per joint, friction ×(1 ± 0.1), start yaw ±2°.");
  if (want("straight")) {
    heading("Straight walk over the 6 m field (FUmanoid, 4 steps/s)",
            "From one end line (x = −3 m) to the other; a run ends at the far line, a fall, or 0.25 m beyond a line. "
            "Thesis (§8, 10 runs a setting): stable up to 72 mm, 24.7 cm/s top speed (theory 28.8 cm/s at 72 mm), "
            "60 m without a fall; beyond 72 mm slower (yaw drift, early impacts).");
    straight(rep, o, sim::WalkRobot::fumanoid, {20, 40, 60, 72, 80, 90});
  }
  if (want("shift")) {
    heading("Weight-shift policies compared (FUmanoid, 6 m)", "");
    weight_shift(rep, o);
  }
  if (want("omni")) {
    heading("Omnidirectional walking (FUmanoid)",
            std::string("Velocities achieved over the second half of a ") + (o.quick ? "6" : "12") +
                " s walk (after the slow start and the input filter), in the torso's own frame.");
    omni(rep, o);
  }
  if (want("square")) {
    heading("A closed 1 m square on odometry alone (FUmanoid)",
            "The behaviour sees only the walker's odometry (the support feet's kinematics); the error is the true "
            "end pose against the start.");
    square(rep, o);
  }
  if (want("startstop")) {
    heading("Start and stop (FUmanoid)",
            "Start, walk 2.5 s with a varying command (up to 0.2 m/s, ±0.03 m/s sideways, ±0.4 rad/s), stop; the next "
            "start 1 s after standing. The walker stands when its closing step ends; the robot itself then rocks on "
            "its soles until it is at rest.");
    start_stop(rep, o);
  }
  if (want("drift")) {
    heading("What makes it drift: one joint group's servos off by a tick (FUmanoid, 72 mm, 6 m)",
            "Only the servo zero offsets of the group (seeds 1000 + run), no friction or start-yaw perturbation.");
    drift(rep, o);
  }
  if (want("sync")) {
    heading("Step synchronisation under a bus delay and slower or faster servos (FUmanoid, 72 mm, 6 m)",
            "Impact error: the swing foot's measured touchdown (load cells) against the planned end of its step.");
    sync(rep, o);
  }
  if (want("op3")) {
    heading("The ROBOTIS OP3, same walker, its own numbers (straight 6 m)", "");
    straight(rep, o, sim::WalkRobot::op3, {40, 60, 72});
  }
  if (want("plots")) {
    heading("Plots", "");
    plots(rep, o);
  }
  if (!o.readme.empty()) {
    if (o.only.empty() && o.runs >= 10) {
      replace_block(o.readme, rep.md.str(), "walk_experiments");
    } else {
      std::fprintf(stderr, "walk_experiments: --readme needs every experiment at >= 10 runs; not rewritten\n");
    }
  }
  return 0;
}
