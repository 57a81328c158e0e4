#include "push_test.hpp"

#include "fumanoid_model.hpp"
#include "pendulum.hpp"

#include <algorithm>
#include <cmath>

namespace legkit::sim {

const char* to_string(PushGait g) { return g == PushGait::in_place ? "in place" : "forward"; }
const char* to_string(PushFrom f) {
  switch (f) {
    case PushFrom::left: return "left";
    case PushFrom::right: return "right";
    case PushFrom::front: return "front";
    case PushFrom::back: return "back";
  }
  return "?";
}

namespace {
constexpr double g0 = 9.80665;
constexpr double pi = 3.14159265358979323846;
}  // namespace

StabilizerSetup ankle_stabilizer() {
  StabilizerSetup s;
  s.ankle = true;
  return s;
}
StabilizerSetup thesis_stabilizer() {
  StabilizerSetup s = ankle_stabilizer();
  s.hip = true;
  return s;
}
StabilizerSetup recommended_stabilizer() {
  StabilizerSetup s = ankle_stabilizer();  // the hip strategy lowered survival in every setting tried
  s.capture = true;
  return s;
}
StabilizerSetup sagittal_stabilizer() {
  StabilizerSetup s = recommended_stabilizer();
  s.sagittal_ankle = true;
  return s;
}

double push_release_angle_rad(double energy_J, const PendulumParams& p) {
  for (std::size_t i = 0; i < thesis_push_energies_J.size(); ++i)
    if (std::abs(energy_J - thesis_push_energies_J[i]) < 1e-9) return thesis_push_angles_deg[i] * pi / 180.0;
  const double c = 1.0 - energy_J / (p.bob_mass_kg * g0 * p.length_m);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

double pendulum_swing_time_s(double angle_rad, const PendulumParams& p) {
  return std::sqrt(p.length_m / g0) * std::comp_ellint_1(std::sin(angle_rad / 2.0));
}

WalkSetup PushTest::setup(double duration_s) const {
  WalkSetup s;
  s.robot = WalkRobot::fumanoid;
  s.params = walk_params(WalkRobot::fumanoid);
  s.behaviour = constant_walk({gait_ == PushGait::forward ? forward_speed_m_s : 0.0, 0.0, 0.0});
  s.duration_s = duration_s;
  s.stabilizer = stabilizer_;
  s.stop_at_field_edge = false;
  return s;
}

PushTest::PushTest(PushGait gait, std::optional<StabilizerSetup> stabilizer)
    : gait_(gait), stabilizer_(std::move(stabilizer)) {
  WalkSetup s = setup(window_start_s + 1.0 + survive_s + 0.2);
  s.keep_log = true;
  WalkResult r = run_walk(s);
  baseline_ok_ = !r.fell && !r.walker_fallen;
  log_ = std::move(r.log);
}

std::pair<int, double> PushTest::gait_at(double t) const {
  std::pair<int, double> g{0, 0.0};
  for (const WalkLogRow& row : log_)
    if (row.t <= t) g = {row.swing, row.step_progress};
  return g;
}

PushOutcome PushTest::push(double energy_J, PushFrom from, double phase, WalkResult* detail,
                           const std::string& csv_path, const RenderOptions* render) const {
  PushOutcome o;
  const double cycle_s = 2.0 / walk_params(WalkRobot::fumanoid).steps_per_s;
  const double t_hit = window_start_s + phase * cycle_s;
  // Where the torso is at t_hit in the undisturbed walk.
  Eigen::Vector3d torso = Eigen::Vector3d::Zero();
  for (const WalkLogRow& row : log_)
    if (row.t <= t_hit) torso = row.torso;
  const FumanoidModelOptions mo;
  PushSetup push;
  const double z = 0.45;  // as in test_sim_pendulum: the torso box's side, 0.45 m above the ground
  const double cx = mo.torso_box_centre_m.x();
  switch (from) {
    case PushFrom::left:
      push.pendulum.p_World_impact = Eigen::Vector3d(torso.x() + cx, torso.y() + mo.torso_box_half_m.y(), z);
      push.pendulum.push_dir = Eigen::Vector3d(0, -1, 0);
      break;
    case PushFrom::right:
      push.pendulum.p_World_impact = Eigen::Vector3d(torso.x() + cx, torso.y() - mo.torso_box_half_m.y(), z);
      push.pendulum.push_dir = Eigen::Vector3d(0, 1, 0);
      break;
    case PushFrom::front:
      push.pendulum.p_World_impact = Eigen::Vector3d(torso.x() + cx + mo.torso_box_half_m.x(), torso.y(), z);
      push.pendulum.push_dir = Eigen::Vector3d(-1, 0, 0);
      break;
    case PushFrom::back:
      push.pendulum.p_World_impact = Eigen::Vector3d(torso.x() + cx - mo.torso_box_half_m.x(), torso.y(), z);
      push.pendulum.push_dir = Eigen::Vector3d(1, 0, 0);
      break;
  }
  push.release_angle_rad = push_release_angle_rad(energy_J, push.pendulum);
  push.release_time_s = t_hit - pendulum_swing_time_s(push.release_angle_rad, push.pendulum);
  WalkSetup s = setup(t_hit + survive_s + 0.05);
  s.push = push;
  s.csv_path = csv_path;
  s.keep_log = detail != nullptr;
  if (render) s.render = *render;
  WalkResult r = run_walk(s);
  o.hit = r.push_hit;
  o.energy_J = r.push_energy_J;
  o.impact_s = r.push_time_s;
  o.planned_s = t_hit;
  const bool fell = r.fell || r.walker_fallen;
  if (fell) o.fall_s = r.walker_fallen ? (r.fell ? std::min(r.fall_time_s, r.walker_fallen_s) : r.walker_fallen_s) : r.fall_time_s;
  o.survived = o.hit && !fell;
  o.phase = std::fmod((o.hit ? o.impact_s : t_hit) - window_start_s, cycle_s) / cycle_s;
  if (o.phase < 0) o.phase += 1.0;
  if (detail) *detail = std::move(r);
  return o;
}

}  // namespace legkit::sim
