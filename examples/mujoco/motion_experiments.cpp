// The motions from walking (thesis §7, legkit/gait/footstep.hpp, kick.hpp) in
// MuJoCo on the FUmanoid with a ball: kicks from walking, positioning steps,
// a footstep path around a post and back. Seeded; every figure with its run
// count and seeds.
//
//   motion_experiments [--runs N] [--out DIR] [--dribble | --path] [--readme FILE]
//   motion_experiments --render DIR [--out DIR]
//
// --runs: kicks and positioning steps per experiment (default 20 kicks, 50
// positioning steps; N sets both); --kick-window NEAR FAR: where the ball
// lies ahead of the standing robot, m (default 0.10 0.40); --readme: replace the block between
// <!-- motion_experiments:begin --> and <!-- motion_experiments:end --> in FILE
// (only at the full counts: kicks >= 20, positioning steps >= 50); --render:
// records the kick of seed 100 into DIR (PNGs, MP4, animation; the animation
// copied to --out as motion_kick.webp), instead of the tables.
#include "sim/report.hpp"
#include "sim/walk_runner.hpp"

#include "legkit/robots/fumanoid_walk.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace legkit;
using namespace legkit::sim;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double walk_speed = 0.15;  // m/s toward the ball (assumed: well inside the walk's range)

// ---- kicks -------------------------------------------------------------------

struct KickOutcome {
  bool accepted = false, touched_kicking_foot = false, fell = false;
  double t_accept = -1.0;
  double travel_m = 0.0, forward_m = 0.0, direction_err_deg = 0.0, ball_speed = 0.0;
  gait::KickStatus last_refusal = gait::KickStatus::too_far;
};

/// Walk toward a ball at a seeded place; kick (or, baseline, just walk on
/// and stop at the same times as the kick run did: t_accept).
/// How far ahead of the standing robot the ball is placed, m (uniform). The
/// default is the kick test's window of issue 11 (10–40 cm ahead): the nearest
/// balls are inside the approach step's minimum once the walk has started,
/// and are refused as too close (counted in the table).
struct KickWindow {
  double near_m = 0.10, far_m = 0.40;
};

std::string range_m(const KickWindow& w) {
  char b[64];
  std::snprintf(b, sizeof b, "%.2f–%.2f", w.near_m, w.far_m);
  return b;
}

KickOutcome kick_run(const KickWindow& window, std::uint32_t seed, bool kick, double t_accept = -1.0,
                     WalkResult* out = nullptr, const RenderOptions* render = nullptr) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(window.near_m, window.far_m), uy(-0.03, 0.03), side(0.0, 1.0);
  const double foot_y = side(rng) < 0.5 ? 0.05 : -0.05;  // in front of the left or the right foot
  BallParams ball;
  ball.p_World_xy = Eigen::Vector2d(ux(rng), foot_y + uy(rng));
  struct State {
    bool accepted = false;
    double t_accept = -1.0;
    Side foot = Side::left;
    gait::KickStatus last = gait::KickStatus::too_far;
    bool requested = false;
  };
  auto st = std::make_shared<State>();
  if (!kick && t_accept > 0.0) {
    st->accepted = true;
    st->t_accept = t_accept;
  }
  WalkSetup setup;
  setup.ball = ball;
  setup.duration_s = 9.0;
  setup.keep_log = out != nullptr;
  if (render) setup.render = *render;
  setup.behaviour = [st, kick](WalkControl& w) {
    if (w.state == gait::WalkerState::standing && w.steps == 0) w.start = true;
    w.command = WalkCommand<double>(walk_speed, 0.0, 0.0);
    if (kick && !st->accepted && w.state == gait::WalkerState::walking && w.ball_torso)
      w.kick = gait::KickRequest<double>{w.ball_torso->x(), w.ball_torso->y(), gait::KickFoot::nearer};
    if (st->accepted && w.time_s > st->t_accept + 2.0) w.stop = true;
    if (st->accepted && w.time_s > st->t_accept + 3.5) w.end_run = true;
  };
  // The walker answers after the call (WalkControl::kick_result): read it on the next one.
  const Behaviour inner = setup.behaviour;
  setup.behaviour = [st, inner](WalkControl& w) {
    if (st->requested && !st->accepted) {  // the previous call's request was answered into kick_result
      st->last = w.kick_result.status;
      if (w.kick_result.accepted()) {
        st->accepted = true;
        st->t_accept = w.time_s;
        st->foot = w.kick_result.foot;
      }
    }
    inner(w);
    st->requested = w.kick.has_value();
  };
  const WalkResult r = run_walk(setup);
  if (out) *out = r;
  KickOutcome o;
  o.accepted = kick && st->accepted;
  o.t_accept = st->t_accept;
  o.last_refusal = st->last;
  o.fell = r.fell;
  const Eigen::Vector2d d = (r.ball_end - r.ball_start).head<2>();
  o.travel_m = d.norm();
  o.forward_m = d.x();
  o.direction_err_deg = d.norm() > 0.01 ? std::atan2(d.y(), d.x()) * 180.0 / pi : 0.0;
  o.ball_speed = r.ball_max_speed_m_s;
  const std::size_t k = st->foot == Side::left ? 0 : 1;
  o.touched_kicking_foot = st->accepted && r.ball_foot_frames[k] > 0;
  return o;
}

// ---- positioning steps ---------------------------------------------------------

struct PositioningOutcome {
  bool served = false, standing = false, fell = false;
  double pos_err_m = 0.0, yaw_err_deg = 0.0, still_m = 0.0;
};

PositioningOutcome positioning_run(std::uint32_t seed) {
  std::mt19937 rng(seed);
  const gait::FootstepParams<double> fp{};
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double sg = u(rng) < 0.5 ? 1.0 : -1.0;  // left or right, by the side of y
  const Eigen::Vector3d target(-fp.max_backward_m + u(rng) * (fp.max_forward_m + fp.max_backward_m),
                               sg * (0.002 + u(rng) * (fp.max_outward_m - 0.002)), sg * u(rng) * fp.max_turn_rad);
  auto sent = std::make_shared<bool>(false);
  WalkSetup setup;
  setup.duration_s = 4.5;
  setup.keep_log = true;
  setup.behaviour = [sent, target](WalkControl& w) {
    if (!*sent) w.positioning = target;
    *sent = true;
  };
  const WalkResult r = run_walk(setup);
  PositioningOutcome o;
  o.fell = r.fell;
  for (const StepRecord& s : r.step_log)
    if (s.source == gait::StepSource::positioning) {
      o.served = true;
      o.pos_err_m = std::hypot(s.placed.x_m - s.planned.x_m, s.placed.y_m - s.planned.y_m);
      o.yaw_err_deg = std::abs(s.placed.yaw_rad - s.planned.yaw_rad) * 180.0 / pi;
    }
  o.standing = !r.log.empty() && r.log.back().state == gait::WalkerState::standing;
  // Standing still: the torso's travel over the last 0.5 s.
  if (!r.log.empty()) {
    const double t_end = r.log.back().t;
    for (const WalkLogRow& row : r.log)
      if (row.t >= t_end - 0.5) {
        o.still_m = (r.log.back().torso.head<2>() - row.torso.head<2>()).norm();
        break;
      }
  }
  return o;
}

// ---- a footstep path around a post and back -------------------------------------

/// The plan: 0.5 m straight, a left U-turn around a post 0.25 m to the
/// robot's left of the path's end, straight back (footstep.hpp's placements).
std::vector<gait::Footstep<double>> post_path() {
  std::vector<gait::Footstep<double>> p;
  const double step = 0.05;
  for (int k = 0; k < 10; ++k) p.push_back({k % 2 ? Side::right : Side::left, step, 0.0, 0.0});
  // U-turn: 12 pairs; the left (leading) foot opens by yaw, the right closes.
  const int pairs = 12;
  const double yaw = pi / pairs;
  for (int k = 0; k < pairs; ++k) {
    p.push_back({Side::left, 0.04, 0.0, yaw});
    p.push_back({Side::right, 0.04, 0.0, 0.0});
  }
  for (int k = 0; k < 10; ++k) p.push_back({k % 2 ? Side::right : Side::left, step, 0.0, 0.0});
  return p;
}

struct PathOutcome {
  bool fell = false, completed = false;
  int planned = 0, events = 0, duplicate_or_missing = 0;
  double err_mean_m = 0.0, err_max_m = 0.0, yaw_err_max_deg = 0.0, end_from_start_m = 0.0, end_yaw_deg = 0.0;
  double on_time = 0.0, impact_err_ms = 0.0;
};

PathOutcome path_run(std::uint32_t seed, bool perturbed, WalkResult* out = nullptr,
                     WeightShiftKind shift = WeightShiftKind::lipm) {
  const std::vector<gait::Footstep<double>> plan = post_path();
  auto next = std::make_shared<std::size_t>(0);
  WalkSetup setup;
  setup.duration_s = 40.0;
  setup.perturb.enabled = perturbed;
  setup.perturb.seed = seed;
  setup.perturb.yaw_deg = 0.0;
  setup.keep_log = out != nullptr;
  setup.weight_shift = shift;
  setup.behaviour = [next, plan](WalkControl& w) {
    // A planner keeping three steps ahead of the walker.
    while (*next < plan.size() && w.footsteps_queued + w.footsteps.size() < 3) w.footsteps.push_back(plan[(*next)++]);
    if (*next == plan.size() && w.footsteps_queued == 0 && w.footsteps.empty() && w.state == gait::WalkerState::standing &&
        w.steps > 0)
      w.end_run = true;
  };
  const WalkResult r = run_walk(setup);
  if (out) *out = r;
  PathOutcome o;
  o.fell = r.fell;
  o.planned = int(plan.size());
  std::vector<int> seen(plan.size() + 1, 0);
  Stats e;
  std::uint32_t first = 0;
  for (const StepRecord& s : r.step_log) {
    if (s.source != gait::StepSource::footstep) continue;
    if (first == 0) first = s.footstep_id;
    ++o.events;
    const std::size_t i = s.footstep_id - first;
    if (i < seen.size()) ++seen[i];
    e.add(std::hypot(s.placed.x_m - s.planned.x_m, s.placed.y_m - s.planned.y_m));
    o.yaw_err_max_deg = std::max(o.yaw_err_max_deg, std::abs(s.placed.yaw_rad - s.planned.yaw_rad) * 180.0 / pi);
  }
  for (std::size_t i = 0; i < plan.size(); ++i) o.duplicate_or_missing += seen[i] == 1 ? 0 : 1;
  o.completed = o.events == o.planned && o.duplicate_or_missing == 0;
  o.err_mean_m = e.mean();
  o.err_max_m = e.max();
  o.end_from_start_m = (r.p_end - r.p_start).head<2>().norm();
  const int timed = r.timing[1] + r.timing[2] + r.timing[3] + r.timing[4];
  o.on_time = timed > 0 ? double(r.timing[1]) / timed : 0.0;
  o.impact_err_ms = 1e3 * r.impact_error_mean_abs_s;
  o.end_yaw_deg = std::remainder(r.yaw_end - r.yaw_start, 2.0 * pi) * 180.0 / pi;
  return o;
}

// ---- ortho-dribbling --------------------------------------------------------------

struct DribbleOutcome {
  bool fell = false, lost = false;
  double ball_sideways_m = 0.0, ball_forward_m = 0.0, time_s = 0.0, speed_m_s = 0.0, robot_sideways_m = 0.0;
};

/// The robot walks left with the right foot in front; the ball starts
/// against the right foot's inner edge, ahead of the left foot (seeded ±1 cm).
/// The behaviour holds the ball's distance ahead with vx (a P controller on
/// what it sees) and walks left at the dribbling speed.
DribbleOutcome dribble_run(std::uint32_t seed, WalkResult* out = nullptr) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  const fumanoid::WalkAdaptor<double> robot;
  const fumanoid::LegDimensions<double> dims{};
  gait::DribbleParams<double> dp;
  dp.front = Side::right;
  const double nx = robot.neutral_sole(Side::left).x(), r = 0.03;
  // Between the back foot's toe (+ the ball's radius) and the front foot's toe.
  const double x_lo = nx - dp.stagger_m + 0.5 * dims.foot_length + r, x_hi = nx + dp.stagger_m + 0.5 * dims.foot_length;
  const double x_ball = 0.5 * (x_lo + x_hi);
  const double y_inner = robot.neutral_sole(Side::right).y() + dp.narrow_m + 0.5 * dims.foot_width;
  BallParams ball;
  ball.p_World_xy = Eigen::Vector2d(x_ball + u(rng), y_inner + r + 0.005 + u(rng));
  struct State {
    bool lost = false;
    double t_end = -1.0;
  };
  auto st = std::make_shared<State>();
  WalkSetup setup;
  setup.ball = ball;
  setup.duration_s = 30.0;
  setup.keep_log = out != nullptr;
  setup.behaviour = [st, dp, x_ball, y_inner, r](WalkControl& w) {
    if (w.state == gait::WalkerState::standing && w.steps == 0) {
      w.start = true;
      w.dribble = dp;
    }
    double vx = 0.0;
    if (w.ball_torso) {
      vx = std::clamp(2.0 * (w.ball_torso->x() - x_ball), -dp.max_vx, dp.max_vx);
      // Lost: behind the back foot's toe, or between the legs (inside the front foot's edge).
      if (w.ball_torso->x() < x_ball - 0.06 || w.ball_torso->y() < y_inner - r || w.ball_torso->norm() > 0.5) st->lost = true;
    }
    w.command = WalkCommand<double>(vx, dp.max_vy, 0.0);
    if (st->lost) w.end_run = true;
  };
  const WalkResult res = run_walk(setup);
  if (out) *out = res;
  DribbleOutcome o;
  o.fell = res.fell;
  o.lost = st->lost;
  o.ball_sideways_m = res.ball_end.y() - res.ball_start.y();
  o.ball_forward_m = res.ball_end.x() - res.ball_start.x();
  o.robot_sideways_m = res.p_end.y() - res.p_start.y();
  o.time_s = (res.fell ? res.fall_time_s : res.end_time_s) - std::max(0.0, res.walk_start_s);
  o.speed_m_s = o.time_s > 0.0 ? o.ball_sideways_m / o.time_s : 0.0;
  return o;
}

// ---- plots ----------------------------------------------------------------------

/// Torso, ball and the soles at each step's event, every 5th log row.
void write_paths(const std::string& csv, const WalkResult& r) {
  std::ofstream f(csv);
  f << "t,torso_x,torso_y,ball_x,ball_y\n";
  for (std::size_t i = 0; i < r.log.size(); i += 5) {
    const WalkLogRow& row = r.log[i];
    f << row.t << "," << row.torso.x() << "," << row.torso.y() << ",";
    if (row.ball) {
      f << row.ball->x() << "," << row.ball->y() << "\n";
    } else {
      f << "NaN,NaN\n";
    }
  }
}

/// Per step: the sole placed (ground truth) and where the plan put it from
/// the support sole's real pose (footstep.hpp's convention).
void write_steps(const std::string& csv, const WalkResult& r) {
  std::ofstream f(csv);
  f << "side,source,placed_x,placed_y,placed_yaw,planned_x,planned_y,planned_yaw\n";
  for (const StepRecord& s : r.step_log) {
    const double yaw = s.support_world.z() + s.planned.yaw_rad;
    const double m = s.support_world.z() + 0.5 * s.planned.yaw_rad, c = std::cos(m), sn = std::sin(m);
    const double dx = s.planned.x_m + s.neutral.x(), dy = s.planned.y_m + s.neutral.y();
    f << (s.side == Side::left ? 0 : 1) << "," << int(s.source) << "," << s.swing_world.x() << "," << s.swing_world.y() << ","
      << s.swing_world.z() << "," << s.support_world.x() + c * dx - sn * dy << "," << s.support_world.y() + sn * dx + c * dy
      << "," << yaw << "\n";
  }
}

bool plots(const std::string& dir, const WalkResult& kick, const WalkResult& path, const WalkResult& dribble) {
  write_paths(dir + "/motions_kick.csv", kick);
  write_steps(dir + "/motions_kick_steps.csv", kick);
  write_paths(dir + "/motions_path.csv", path);
  write_steps(dir + "/motions_path_steps.csv", path);
  write_paths(dir + "/motions_dribble.csv", dribble);
  write_steps(dir + "/motions_dribble_steps.csv", dribble);
  const std::string gp = dir + "/motions.gp";
  std::ofstream g(gp);
  g << "set datafile separator ','\nset terminal pngcairo size 1000,480 font ',10' noenhanced\nset key outside right\n"
       "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\n";
  // A sole as a short heading arrow from its centre.
  const auto soles = [&](const std::string& file, int xc, int yc, int yawc, const char* colour, const char* title) {
    return "'" + file + "' using " + std::to_string(xc) + ":" + std::to_string(yc) + ":(0.05*cos($" + std::to_string(yawc) +
           ")):(0.05*sin($" + std::to_string(yawc) + ")) with vectors head size 0.01,20 lc rgb '" + colour + "' title '" +
           title + "'";
  };
  g << "set xrange [-0.1:1.3]\nset yrange [-0.3:0.3]\n";
  g << "set output '" << dir << "/motions_kick.png'\nset title 'Kick from walking (seed 100): torso, ball, the soles placed'\n";
  g << "plot '" << dir << "/motions_kick.csv' using 2:3 with lines lw 2 lc rgb '#8000a0' title 'torso', '' using 4:5 with "
       "lines lw 2 lc rgb '#e07000' title 'ball', "
    << soles(dir + "/motions_kick_steps.csv", 3, 4, 5, "#3070b0", "soles placed") << "\n";
  g << "set output '" << dir << "/motions_path.png'\nset title 'Footstep path around a post and back (nominal): planned vs placed soles'\n";
  g << "set xrange [-0.1:1.0]\nset yrange [-0.15:0.85]\n";
  g << "set object 1 circle at 0.5,0.36 size 0.03 fc rgb '#808080' fs solid\n";  // the post, at the U-turn's centre
  g << "plot '" << dir << "/motions_path.csv' using 2:3 with lines lw 1 lc rgb '#8000a0' title 'torso', "
    << soles(dir + "/motions_path_steps.csv", 6, 7, 8, "#c07020", "planned") << ", "
    << soles(dir + "/motions_path_steps.csv", 3, 4, 5, "#3070b0", "placed") << "\n";
  g << "unset object 1\nset xrange [-0.7:0.5]\nset yrange [-0.1:1.6]\nset xtics 0.2\n";
  g << "set output '" << dir << "/motions_dribble.png'\nset title 'Ortho-dribbling (seed 900): torso and ball'\n";
  g << "plot '" << dir << "/motions_dribble.csv' using 2:3 with lines lw 2 lc rgb '#8000a0' title 'torso', '' using 4:5 with "
       "lines lw 2 lc rgb '#e07000' title 'ball'\n";
  g.close();
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) return false;
  return std::system(("gnuplot '" + gp + "'").c_str()) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  const auto t_start = std::chrono::steady_clock::now();
  int kicks = 20, positionings = 50;
  bool only_dribble = false;
  std::string out = "docs/img";
  std::string readme;
  bool only_path = false;
  std::string render_dir;
  KickWindow window;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
      kicks = positionings = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
      out = argv[++i];
    } else if (std::strcmp(argv[i], "--path") == 0) {
      only_path = true;
    } else if (std::strcmp(argv[i], "--dribble") == 0) {
      only_dribble = true;
    } else if (std::strcmp(argv[i], "--readme") == 0 && i + 1 < argc) {
      readme = argv[++i];
    } else if (std::strcmp(argv[i], "--kick-window") == 0 && i + 2 < argc) {
      window.near_m = std::atof(argv[++i]);
      window.far_m = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--render") == 0 && i + 1 < argc) {
      render_dir = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--runs N] [--kick-window NEAR FAR] [--readme FILE] [--render DIR]\n", argv[0]);
      return 2;
    }
  }
  if (!render_dir.empty()) {  // the kick of seed 100 recorded (recorder.hpp), instead of the tables
    RenderOptions ro;
    ro.dir = render_dir;
    ro.name = "motion_kick";
    ro.caption = "FUmanoid: kick from walking (seed 100)";
    WalkResult r;
    const KickOutcome k = kick_run(window, 100, true, -1.0, &r, &ro);
    std::printf("kick seed 100: accepted %d, ball travel %.2f m, fell %d\n%s", k.accepted, k.travel_m, k.fell,
                summary(r.render).c_str());
    if (!r.render.animation.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(out, ec);
      const std::string to = out + "/motion_kick" + std::filesystem::path(r.render.animation).extension().string();
      std::filesystem::copy_file(r.render.animation, to, std::filesystem::copy_options::overwrite_existing, ec);
      std::printf("animation: %s%s\n", to.c_str(), ec ? (" NOT copied: " + ec.message()).c_str() : "");
    }
    return r.render.status == RenderStatus::ok ? 0 : 1;
  }
  std::ostringstream md;
  char buf[512];
  const std::string cmd = "`build/release/examples/mujoco/motion_experiments --readme README.md`";

  if (only_dribble || only_path) kicks = positionings = 0;
  // Kicks vs walking into the ball, same seeds.
  int accepted = 0, touched = 0, falls_k = 0, falls_w = 0;
  std::map<std::string, int> refused;  // the last refusal of each kick never accepted
  Stats travel_k, travel_w, fwd_k, fwd_w, dir_k, speed_k, speed_w;
  for (int i = 0; i < kicks; ++i) {
    const std::uint32_t seed = 100 + std::uint32_t(i);
    const KickOutcome k = kick_run(window, seed, true), w = kick_run(window, seed, false, k.t_accept);
    accepted += k.accepted;
    if (!k.accepted) ++refused[gait::to_string(k.last_refusal)];
    touched += k.touched_kicking_foot;
    falls_k += k.fell;
    falls_w += w.fell;
    travel_k.add(k.travel_m);
    travel_w.add(w.travel_m);
    fwd_k.add(k.forward_m);
    fwd_w.add(w.forward_m);
    if (k.travel_m > 0.01) dir_k.add(std::abs(k.direction_err_deg));
    speed_k.add(k.ball_speed);
    speed_w.add(w.ball_speed);
    std::printf("kick seed %u: accepted %d (last %s) touched %d fell %d travel %.3f fwd %.3f dir %.1f deg | walk-in travel %.3f fell %d\n",
                seed, k.accepted, gait::to_string(k.last_refusal), k.touched_kicking_foot, k.fell, k.travel_m, k.forward_m,
                k.direction_err_deg, w.travel_m, w.fell);
    std::fflush(stdout);
  }
  md << "Kicks from walking (" << kicks << " runs, seeds 100–" << 100 + kicks - 1
     << "; ball " << range_m(window) << " m ahead, ±3 cm about a foot's line; the robot walks at " << walk_speed
     << " m/s and asks for a kick every behaviour tick until it is accepted, stops 2 s later), against walking into the same ball (the same command, stopped at the same time):\n\n";
  md << "| | kick | walking into it |\n|---|---|---|\n";
  std::snprintf(buf, sizeof buf, "| accepted / touched by the kicking foot | %d / %d of %d | – |\n", accepted, touched, kicks);
  md << buf;
  std::string why;
  for (const auto& [reason, n] : refused) why += (why.empty() ? "" : ", ") + std::to_string(n) + " " + reason;
  md << "| never accepted (the last refusal) | " << (why.empty() ? std::string("none") : why) << " | – |\n";
  std::snprintf(buf, sizeof buf, "| ball travel, median (min–max), m | %.2f (%.2f–%.2f) | %.2f (%.2f–%.2f) |\n",
                travel_k.median(), travel_k.min(), travel_k.max(), travel_w.median(), travel_w.min(), travel_w.max());
  md << buf;
  std::snprintf(buf, sizeof buf, "| ball forward travel, mean, m | %.2f | %.2f |\n", fwd_k.mean(), fwd_w.mean());
  md << buf;
  std::snprintf(buf, sizeof buf, "| direction error, mean \\|°\\| (max) | %.1f (%.1f) | – |\n", dir_k.mean(), dir_k.max());
  md << buf;
  std::snprintf(buf, sizeof buf, "| ball's top speed, mean, m/s | %.2f | %.2f |\n", speed_k.mean(), speed_w.mean());
  md << buf;
  std::snprintf(buf, sizeof buf, "| falls | %d | %d |\n\n", falls_k, falls_w);
  md << buf;

  // Positioning steps.
  int served = 0, standing = 0, falls_p = 0;
  Stats pos_err, yaw_err, still;
  for (int i = 0; i < positionings; ++i) {
    const std::uint32_t seed = 500 + std::uint32_t(i);
    const PositioningOutcome p = positioning_run(seed);
    served += p.served;
    standing += p.standing;
    falls_p += p.fell;
    if (p.served) {
      pos_err.add(p.pos_err_m);
      yaw_err.add(p.yaw_err_deg);
    }
    still.add(p.still_m);
    std::printf("positioning seed %u: served %d standing %d fell %d err %.4f m %.2f deg still %.4f\n", seed, p.served,
                p.standing, p.fell, p.pos_err_m, p.yaw_err_deg, p.still_m);
    std::fflush(stdout);
  }
  md << "Positioning steps from standing (" << positionings << " runs, seeds 500–" << 500 + positionings - 1
     << "; x, y, yaw uniform inside the reach of `FootstepParams`): placement error of the swing foot relative to the "
        "support foot (ground truth at the step's event), then standing:\n\n";
  md << "| served | position error, mean / max, mm | yaw error, mean / max, ° | standing at the end | torso travel in the last 0.5 s, max, mm | falls |\n|---|---|---|---|---|---|\n";
  std::snprintf(buf, sizeof buf, "| %d of %d | %.1f / %.1f | %.2f / %.2f | %d | %.1f | %d |\n\n", served, positionings,
                1e3 * pos_err.mean(), 1e3 * pos_err.max(), yaw_err.mean(), yaw_err.max(), standing, 1e3 * still.max(),
                falls_p);
  md << buf;

  // The footstep path.
  md << "A footstep path (" << post_path().size()
     << " steps: 0.5 m out, a U-turn around a post, back; a planner keeps three steps queued), nominal and with seeded "
        "servo-zero and friction perturbations (seeds 1–4); the walker's LIPM sway against the preview-control sway "
        "(`gait/preview_sway.hpp`: the ZMP reference along the queued footsteps, the thesis' future work):\n\n";
  md << "| weight shift | run | events / planned | each step once | placement error, mean / max, mm | yaw error max, ° | end: from start, m / yaw, ° | impacts on time, % / mean \\|error\\|, ms | fall |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const WeightShiftKind shift : {WeightShiftKind::lipm, WeightShiftKind::preview})
    for (int i = 0; i < (only_dribble ? 0 : 5); ++i) {
      const PathOutcome p = path_run(std::uint32_t(i), i > 0, nullptr, shift);
      std::snprintf(buf, sizeof buf, "| %s | %s | %d / %d | %s | %.1f / %.1f | %.1f | %.2f / %.0f | %.0f / %.1f | %s |\n",
                    to_string(shift), i == 0 ? "nominal" : ("seed " + std::to_string(i)).c_str(), p.events, p.planned,
                    p.duplicate_or_missing == 0 ? "yes" : "no", 1e3 * p.err_mean_m, 1e3 * p.err_max_m, p.yaw_err_max_deg,
                    p.end_from_start_m, p.end_yaw_deg, 100.0 * p.on_time, p.impact_err_ms, p.fell ? "yes" : "no");
      md << buf;
      std::printf("path %d: %s", i, buf);
      std::fflush(stdout);
    }
  // Ortho-dribbling.
  md << "\nOrtho-dribbling (5 runs, seeds 900–904; ball start ±1 cm; walking left at the dribbling limit "
     << gait::DribbleParams<double>{}.max_vy << " m/s, right foot " << gait::DribbleParams<double>{}.stagger_m * 100
     << " cm ahead, left one as far behind, stance 2 × " << gait::DribbleParams<double>{}.narrow_m * 1000
     << " mm narrower; a run ends at 30 s, a fall, or the ball lost):\n\n";
  md << "| seed | ball pushed sideways, m | ball forward, m | robot sideways, m | time, s | ball speed, cm/s | lost | fall |\n|---|---|---|---|---|---|---|---|\n";
  for (int i = 0; i < (only_path ? 0 : 5); ++i) {
    const std::uint32_t seed = 900 + std::uint32_t(i);
    const DribbleOutcome d = dribble_run(seed);
    std::snprintf(buf, sizeof buf, "| %u | %.2f | %.2f | %.2f | %.1f | %.1f | %s | %s |\n", seed, d.ball_sideways_m,
                  d.ball_forward_m, d.robot_sideways_m, d.time_s, 100.0 * d.speed_m_s, d.lost ? "yes" : "no",
                  d.fell ? "yes" : "no");
    md << buf;
    std::printf("dribble %s", buf);
    std::fflush(stdout);
  }
  if (!only_path) {
    WalkResult k, p, d;
    kick_run(window, 100, true, -1.0, &k);
    path_run(0, false, &p);
    dribble_run(900, &d);
    const bool ok = plots(out, k, p, d);
    md << "\n" << (ok ? "Plots" : "CSV (no gnuplot for the plots)") << " in `" << out
       << "/`: motions_kick.png (seed 100), motions_path.png (nominal), motions_dribble.png (seed 900).\n";
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  char took[96];
  std::snprintf(took, sizeof took, " (took %.0f s wall clock on one core of this machine).\n", wall_s);
  md << "\nRegenerate: " << cmd << took;
  std::printf("\n%s", md.str().c_str());
  if (!readme.empty()) {
    if (kicks >= 20 && positionings >= 50)
      replace_block(readme, md.str(), "motion_experiments");
    else
      std::fprintf(stderr, "motion_experiments: --readme needs the full counts (20 kicks, 50 positioning steps)\n");
  }
  return 0;
}
