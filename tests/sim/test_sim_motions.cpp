// The motions from walking in MuJoCo (FUmanoid, a 60 mm ball): a kick from
// walking moves the ball further than walking into it does, a footstep plan
// completes with exactly one event per step and no fall, a positioning step
// lands where it was sent and the robot then stands. A CI-sized subset of
// examples/mujoco/motion_experiments.
#include <doctest/doctest.h>

#include "walk_runner.hpp"

#include "legkit/robots/fumanoid_walk.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace legkit;
using namespace legkit::sim;

namespace {

struct KickRun {
  WalkResult r;
  bool accepted = false;
  double t_accept = -1.0;
  Side foot = Side::left;
};

/// Walks at 0.15 m/s toward a ball 0.45 m ahead in front of the left foot;
/// kicks (asking every tick until accepted) or not; stops 2 s after the kick
/// was accepted (the baseline at the same time).
KickRun kick_run(bool kick, double t_stop_after = -1.0) {
  struct State {
    bool requested = false, accepted = false;
    double t = -1.0;
    Side foot = Side::left;
  };
  auto st = std::make_shared<State>();
  if (!kick) st->t = t_stop_after;
  WalkSetup setup;
  BallParams ball;
  ball.p_World_xy = Eigen::Vector2d(0.45, 0.05);
  setup.ball = ball;
  setup.duration_s = 8.0;
  setup.behaviour = [st, kick](WalkControl& w) {
    if (st->requested && !st->accepted && w.kick_result.accepted()) {
      st->accepted = true;
      st->t = w.time_s;
      st->foot = w.kick_result.foot;
    }
    if (w.state == gait::WalkerState::standing && w.steps == 0) w.start = true;
    w.command = WalkCommand<double>(0.15, 0.0, 0.0);
    if (kick && !st->accepted && w.state == gait::WalkerState::walking && w.ball_torso)
      w.kick = gait::KickRequest<double>{w.ball_torso->x(), w.ball_torso->y(), gait::KickFoot::nearer};
    st->requested = w.kick.has_value();
    if (st->t > 0.0 && w.time_s > st->t + 2.0) w.stop = true;
    if (st->t > 0.0 && w.time_s > st->t + 3.5) w.end_run = true;
  };
  KickRun k;
  k.r = run_walk(setup);
  k.accepted = st->accepted;
  k.t_accept = st->t;
  k.foot = st->foot;
  return k;
}

}  // namespace

TEST_CASE("a kick from walking moves the ball further forward than walking into it; no fall") {
  const KickRun k = kick_run(true);
  REQUIRE(k.accepted);
  const KickRun w = kick_run(false, k.t_accept);
  CHECK_FALSE(k.r.fell);
  CHECK_FALSE(w.r.fell);
  CHECK(k.r.ball_foot_frames[k.foot == Side::left ? 0 : 1] > 0);  // the kicking foot touched it
  const double kicked = k.r.ball_end.x() - k.r.ball_start.x(), pushed = w.r.ball_end.x() - w.r.ball_start.x();
  INFO("kicked " << kicked << " m, walked into " << pushed << " m");
  CHECK(kicked > pushed);
  CHECK(k.r.ball_max_speed_m_s > w.r.ball_max_speed_m_s);
  int kick_steps = 0;
  for (const StepRecord& s : k.r.step_log) kick_steps += s.source == gait::StepSource::kick;
  CHECK(kick_steps >= 2);
}

TEST_CASE("a footstep plan completes with exactly one event per step, placed as planned, no fall (LIPM and preview sway)") {
  for (const WeightShiftKind shift : {WeightShiftKind::lipm, WeightShiftKind::preview}) {
    CAPTURE(to_string(shift));
    std::vector<gait::Footstep<double>> plan;
    for (int k = 0; k < 8; ++k) plan.push_back({k % 2 ? Side::right : Side::left, 0.05, 0.0, 0.0});
    for (int k = 0; k < 4; ++k) {  // a left turn: the left foot opens, the right closes
      plan.push_back({Side::left, 0.03, 0.0, 0.2});
      plan.push_back({Side::right, 0.03, 0.0, 0.0});
    }
    plan.push_back({Side::left, 0.0, 0.03, 0.0});  // a step sideways, outward
    plan.push_back({Side::right, 0.0, 0.0, 0.0});
    auto next = std::make_shared<std::size_t>(0);
    WalkSetup setup;
    setup.duration_s = 15.0;
    setup.weight_shift = shift;
    setup.behaviour = [next, plan](WalkControl& w) {
      while (*next < plan.size() && w.footsteps_queued + w.footsteps.size() < 3) w.footsteps.push_back(plan[(*next)++]);
      if (*next == plan.size() && w.footsteps_queued == 0 && w.state == gait::WalkerState::standing && w.steps > 0)
        w.end_run = true;
    };
    const WalkResult r = run_walk(setup);
    CHECK_FALSE(r.fell);
    std::vector<int> seen(plan.size(), 0);
    std::uint32_t first = 0;
    double worst = 0.0;
    for (const StepRecord& s : r.step_log) {
      if (s.source != gait::StepSource::footstep) continue;
      if (first == 0) first = s.footstep_id;
      const std::size_t i = s.footstep_id - first;
      REQUIRE(i < plan.size());
      ++seen[i];
      CHECK(s.side == plan[i].swing);
      CHECK(std::abs(s.planned.x_m - plan[i].x_m) < 1e-9);  // the walker's plan is the footstep
      worst = std::max(worst, std::hypot(s.placed.x_m - s.planned.x_m, s.placed.y_m - s.planned.y_m));
    }
    for (std::size_t i = 0; i < plan.size(); ++i) CHECK(seen[i] == 1);
    INFO("worst placement error " << worst << " m");
    CHECK(worst < 0.015);  // within a tenth of the foot's length
  }
}

TEST_CASE("a positioning step lands where it was sent; then the robot stands still") {
  auto sent = std::make_shared<bool>(false);
  WalkSetup setup;
  setup.duration_s = 4.5;
  setup.keep_log = true;
  const Eigen::Vector3d target(0.06, -0.03, -0.2);  // right foot: y and yaw outward to the right
  setup.behaviour = [sent, target](WalkControl& w) {
    if (!*sent) w.positioning = target;
    *sent = true;
  };
  const WalkResult r = run_walk(setup);
  CHECK_FALSE(r.fell);
  int served = 0;
  for (const StepRecord& s : r.step_log)
    if (s.source == gait::StepSource::positioning) {
      ++served;
      CHECK(s.side == Side::right);
      CHECK(std::hypot(s.placed.x_m - target.x(), s.placed.y_m - target.y()) < 0.01);
      CHECK(std::abs(s.placed.yaw_rad - target.z()) < 2.0 * 3.14159265358979323846 / 180.0);
    }
  CHECK(served == 1);
  REQUIRE(!r.log.empty());
  CHECK(r.log.back().state == gait::WalkerState::standing);
  const Eigen::Vector3d end = r.log.back().torso;
  for (const WalkLogRow& row : r.log)
    if (row.t > r.log.back().t - 0.5) CHECK((row.torso - end).head<2>().norm() < 0.002);
}

TEST_CASE("ortho-dribbling pushes the ball sideways without losing it between the legs; no fall") {
  gait::DribbleParams<double> dp;  // right foot in front, walking left
  // The ball against the right foot's inner edge, between the toes of the back and the front foot.
  const fumanoid::WalkAdaptor<double> robot;
  const fumanoid::LegDimensions<double> dims{};
  const double nx = robot.neutral_sole(Side::left).x(), radius = 0.03;
  const double x_ball = nx + 0.5 * dims.foot_length + 0.5 * radius;
  const double y_inner = robot.neutral_sole(Side::right).y() + dp.narrow_m + 0.5 * dims.foot_width;
  BallParams ball;
  ball.p_World_xy = Eigen::Vector2d(x_ball, y_inner + radius + 0.005);
  auto lost = std::make_shared<bool>(false);
  WalkSetup setup;
  setup.ball = ball;
  setup.duration_s = 10.0;
  setup.behaviour = [lost, dp, x_ball, y_inner, radius](WalkControl& w) {
    if (w.state == gait::WalkerState::standing && w.steps == 0) {
      w.start = true;
      w.dribble = dp;
    }
    double vx = 0.0;
    if (w.ball_torso) {
      vx = std::clamp(2.0 * (w.ball_torso->x() - x_ball), -dp.max_vx, dp.max_vx);
      if (w.ball_torso->x() < x_ball - 0.06 || w.ball_torso->y() < y_inner - radius || w.ball_torso->norm() > 0.5) *lost = true;
    }
    w.command = WalkCommand<double>(vx, 0.1, 0.0);  // beyond the dribbling limit: the walker limits it
  };
  const WalkResult r = run_walk(setup);
  CHECK_FALSE(r.fell);
  CHECK_FALSE(*lost);
  const double pushed = r.ball_end.y() - r.ball_start.y();
  INFO("pushed " << pushed << " m sideways");
  CHECK(pushed > 0.3);
  // The lower speed limit: the robot never walks sideways faster than dp.max_vy.
  CHECK((r.p_end.y() - r.p_start.y()) / (r.end_time_s - r.walk_start_s) <= dp.max_vy * 1.05);
  CHECK(r.ball_foot_frames[1] > 0);  // the right (front) foot pushed it
}
