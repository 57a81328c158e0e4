// The Unitree G1's walker adaptor (robots/unitree_g1_walk.hpp): the stance
// (soles level where the adaptor says, the CoM over the footprints' middle,
// inside the limits), the leg IK generated from its chain type (FK of the answer meets
// the target over the walking workspace; bad and unreachable targets get a
// status and a q inside the limits), and the walker on it: float and double.
#include "legkit/gait/walker.hpp"
#include "legkit/robots/unitree_g1_walk.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <random>

using namespace legkit;
namespace g1 = legkit::unitree_g1;

static_assert(legkit::gait::WalkerRobot<legkit::unitree_g1::WalkAdaptor<double>>);
static_assert(legkit::gait::WalkerRobot<legkit::unitree_g1::WalkAdaptor<float>>);
template class legkit::unitree_g1::WalkAdaptor<double>;
template class legkit::unitree_g1::WalkAdaptor<float>;
template class legkit::gait::Walker<legkit::unitree_g1::WalkAdaptor<double>>;

namespace {
template <class S> struct OpenLoop : gait::DefaultPolicies<S> {  // the G1 model has no foot load cells
  using Contact = gait::NoContactSensing<S>;
};

template <class S> S tol() { return S(sizeof(S) == 4 ? 1e-4 : 1e-7); }

template <class S, int N> bool inside(const Vec<S, N>& q, const Vec<S, N>& lo, const Vec<S, N>& hi) {
  for (int j = 0; j < N; ++j)
    if (!std::isfinite(q(j)) || q(j) < lo(j) || q(j) > hi(j)) return false;
  return true;
}
}  // namespace

TEST_CASE_TEMPLATE("G1 stance: soles level at neutral_sole, CoM over the footprints' middle, inside the limits", S,
                   float, double) {
  const g1::WalkAdaptor<S> robot;
  const auto& body = robot.body();
  HumanoidData<g1::BodyChains, S> data;
  forward_kinematics(body, data, robot.stance());
  CHECK(inside(robot.stance(), robot.lower(), robot.upper()));
  for (const Side s : {Side::left, Side::right}) {
    const Pose<S>& X = X_PelvisSole(data, s);
    CHECK((X.p - robot.neutral_sole(s)).norm() < tol<S>());
    CHECK((X.R - Mat3<S>::Identity()).norm() < tol<S>());
  }
  const Vec3<S> c = center_of_mass(body, data);
  const S mid = S(0.5) * (robot.neutral_sole(Side::left).x() + robot.neutral_sole(Side::right).x());
  CHECK(std::abs(c.x() - mid - S(0.5 * (g1::footprint[0][0] + g1::footprint[0][1]))) < S(1e-4));
  CHECK(robot.stance()(g1::BodyChains::leg_offset(Side::left) + g1::KNEE) > S(0.2));  // knees bent
  CHECK(robot.leg_length() > S(0.5));
  CHECK(robot.leg_length() < S(0.8));
  CHECK(robot.com_height() > robot.leg_length());  // the CoM sits above the hips
}

TEST_CASE_TEMPLATE("G1 leg IK over the walking workspace: FK of the answer meets the target", S, float, double) {
  g1::WalkAdaptor<S> robot;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  HumanoidData<g1::BodyChains, S> data;
  int ok = 0, n = 0;
  for (const Side s : {Side::left, Side::right}) {
    Vec<S, g1::BodyChains::dof> q = robot.stance();
    gait::FootTarget<S> t{robot.neutral_sole(s), S(0)};
    for (int k = 0; k < 500; ++k) {  // a random walk of targets, as frames give them: ±15 cm, 8 cm lift, ±0.4 rad
      t.p_TorsoSole = robot.neutral_sole(s) + Vec3<S>(S(0.15 * u(rng)), S(0.06 * u(rng)), S(0.04 + 0.04 * u(rng)));
      t.yaw_rad = S(0.4 * u(rng));
      const gait::LegSolve r = robot.solve_leg(s, t, q);
      ++n;
      CHECK(inside(q, robot.lower(), robot.upper()));
      if (r.status != LegIkStatus::ok) continue;
      ++ok;
      forward_kinematics(robot.body(), data, q);
      const Pose<S>& X = X_PelvisSole(data, s);
      CHECK((X.p - t.p_TorsoSole).norm() < S(10) * tol<S>());  // "ok" is checked on the real chain
      CHECK((X.R - rot_z(t.yaw_rad)).norm() < S(10) * tol<S>());
    }
  }
  MESSAGE("G1 leg IK: " << ok << " of " << n << " workspace targets ok");
  CHECK(ok >= n * 99 / 100);
}

TEST_CASE_TEMPLATE("G1 leg IK: NaN and unreachable targets get a status, a q inside the limits", S, float, double) {
  g1::WalkAdaptor<S> robot;
  Vec<S, g1::BodyChains::dof> q = robot.stance();
  const S nan = std::numeric_limits<S>::quiet_NaN();
  auto r = robot.solve_leg(Side::left, {Vec3<S>(nan, S(0), S(-0.6)), S(0)}, q);
  CHECK(r.status == LegIkStatus::invalid_input);
  CHECK(inside(q, robot.lower(), robot.upper()));
  r = robot.solve_leg(Side::right, {Vec3<S>(S(0), S(-0.1), S(-3)), S(0)}, q);  // 3 m below the pelvis
  CHECK(r.status == LegIkStatus::too_far);
  CHECK(r.clamped);
  CHECK(inside(q, robot.lower(), robot.upper()));
  r = robot.solve_leg(Side::right, {Vec3<S>(S(0), S(-0.1), S(-0.6)), std::numeric_limits<S>::infinity()}, q);
  CHECK(r.status == LegIkStatus::invalid_input);
  CHECK(inside(q, robot.lower(), robot.upper()));
}

TEST_CASE_TEMPLATE("the walker on the G1: 12 s of stepping forward, targets finite and inside the limits", S, float,
                   double) {
  const g1::WalkAdaptor<S> robot;
  gait::WalkerParams<S> p;
  p.steps_per_s = S(2);
  p.lift_m = S(0.05);
  gait::Walker<g1::WalkAdaptor<S>, OpenLoop<S>> w(robot, p);
  SensorReadings<S> s;
  s.imu.accel_m_s2 = Vec3<S>(S(0), S(0), gravity_v<S>);
  w.start();
  w.set_command({S(0.1), S(0), S(0)});
  int ik_failures = 0;
  for (int k = 0; k < 1200; ++k) {
    s.time_s = 0.01 * k;
    const auto f = w.update(s);
    CHECK(inside(f.q, robot.lower(), robot.upper()));
    ik_failures += (f.report.ik[0].status != LegIkStatus::ok || f.report.ik[1].status != LegIkStatus::ok) ? 1 : 0;
  }
  CHECK(w.steps() > 15);
  CHECK(w.odometry().x > S(0.1));  // forward (the filter ramps the command up over steps)
  CHECK(std::abs(w.odometry().y) < S(0.05));
  CHECK(ik_failures == 0);
}
