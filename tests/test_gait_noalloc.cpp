// Real time: a whole walker frame (fall check, foot contact, filter, limiter,
// oscillators, stabiliser slot, both legs' IK) never touches the heap, for
// the FUmanoid and the OP3, float and double. Two witnesses: a counting
// global operator new, and Eigen's EIGEN_RUNTIME_NO_MALLOC check (routed to a
// counter, since eigen_assert is compiled out in release builds): support/alloc_counter.hpp.
#include "support/alloc_counter.hpp"

#include "legkit/gait/preview_sway.hpp"
#include "legkit/gait/walker.hpp"
#include "legkit/robots/fumanoid_walk.hpp"
#include "legkit/robots/op3_walk.hpp"
#include "legkit/robots/unitree_g1_walk.hpp"
#include "legkit/stabilize/ankle_strategy.hpp"
#include "legkit/stabilize/arm_swing.hpp"
#include "legkit/stabilize/capture_point.hpp"
#include "legkit/stabilize/gyro_feedback.hpp"
#include "legkit/stabilize/hip_strategy.hpp"
#include "legkit/stabilize/sagittal_ankle_strategy.hpp"
#include "legkit/stabilize/stabilizer_sum.hpp"
#include "legkit/stabilize/tilt_reduction.hpp"
#include "legkit/stabilize/v_foot_placement.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <utility>
#include <vector>

using namespace legkit;
using legkit::testing::count_allocations;

namespace {
/// Every stabiliser of legkit/stabilize/ in the walker's slot.
template <class S> struct AllStabilizers : gait::DefaultPolicies<S> {
  using Stabilizer = stabilize::StabilizerSum<stabilize::AnkleStrategy<S>, stabilize::HipStrategy<S>,
                                              stabilize::TiltReduction<S>, stabilize::ArmSwing<S>,
                                              stabilize::VFootPlacement<S>, stabilize::CapturePointStepping<S>,
                                              stabilize::SagittalAnkleStrategy<S>, stabilize::GyroFeedback<S>>;
};

struct Listener {
  int n = 0;
  void on_event(const gait::WalkerEvent<float>&) noexcept { ++n; }
  void on_event(const gait::WalkerEvent<double>&) noexcept { ++n; }
};

template <class W> double frames(W& w, Listener& l) {
  using S = typename W::Scalar;
  static_assert(noexcept(w.update(std::declval<const SensorReadings<S>&>())));
  static_assert(noexcept(w.set_command(std::declval<const WalkCommand<S>&>())));
  w.listeners().add(l);
  SensorReadings<S> s;
  double sink = 0.0;
  w.start();
  for (int k = 0; k < 2000; ++k) {
    s.time_s = 0.01 * k;
    const bool left_up = (k / 25) % 2 == 0 && k % 25 > 2;  // a foot lifted every other step
    for (S& c : s.left_foot.load_N) c = left_up ? S(0) : S(12);
    for (S& c : s.right_foot.load_N) c = left_up ? S(12) : S(0);
    if (k % 5 == 0) w.set_command({S(0.2), S(0.05 * std::sin(0.01 * k)), S(0.3)});
    if (k == 1500) w.stop();
    const auto f = w.update(s);
    sink += static_cast<double>(f.q.sum());
  }
  return sink;
}
}  // namespace

TEST_CASE_TEMPLATE("no heap allocation in a walker frame", S, float, double) {
  const fumanoid::WalkAdaptor<S> fu;
  const op3::WalkAdaptor<S> op;
  gait::Walker<fumanoid::WalkAdaptor<S>> a(fu);
  gait::Walker<op3::WalkAdaptor<S>> b(op);
  Listener la, lb;
  double sink = 0.0;
  const auto seen = count_allocations([&] { sink = frames(a, la) + frames(b, lb); });
  INFO("operator new calls " << seen.new_calls << ", Eigen heap allocations " << seen.eigen_mallocs);
  CHECK(seen.none());
  CHECK(std::isfinite(sink));
  CHECK(la.n > 50);  // the frames really walked and delivered events
  CHECK(lb.n > 50);
}

namespace {
/// Footsteps, a positioning step, kicks and ortho-dribbling (thesis §7) between frames.
template <class W> double motion_frames(W& w, Listener& l) {
  using S = typename W::Scalar;
  static_assert(noexcept(w.push_footstep(std::declval<const gait::Footstep<S>&>())));
  static_assert(noexcept(w.positioning_step(S(0), S(0), S(0))));
  static_assert(noexcept(w.kick(std::declval<const gait::KickRequest<S>&>())));
  w.listeners().add(l);
  SensorReadings<S> s;
  s.imu.accel_m_s2 = Vec3<S>(S(0), S(0), gravity_v<S>);
  double sink = 0.0;
  for (int k = 0; k < 3000; ++k) {
    s.time_s = 0.01 * k;
    if (k == 0)
      for (int i = 0; i < 20; ++i)  // beyond the queue's capacity: refused, never grown
        sink += double(w.push_footstep({i % 2 ? Side::right : Side::left, S(0.03), S(0), S(0)}));
    if (k == 900) w.set_command({S(0.2), S(0), S(0)});
    if (k == 900) w.start();
    if (k > 1300 && k < 1600) sink += double(w.kick({S(0.02) * S(k % 20), S(0.05), gait::KickFoot::nearer}).status);
    if (k == 2000) sink += double(w.positioning_step(S(0.04), S(-0.02), S(-0.1)).status);
    if (k == 2400) sink += double(w.dribble(gait::DribbleParams<S>{}));
    if (k == 2400) w.start();
    if (k == 2800) w.stop_dribble();
    const auto f = w.update(s);
    sink += static_cast<double>(f.q.sum());
  }
  return sink;
}
}  // namespace

template <class S> struct PreviewPolicies : gait::DefaultPolicies<S> {
  using WeightShift = gait::PreviewSway<S>;
};

TEST_CASE_TEMPLATE("no heap allocation with footsteps, kicks, positioning steps and dribbling", S, float, double) {
  const fumanoid::WalkAdaptor<S> fu;
  gait::Walker<fumanoid::WalkAdaptor<S>> a(fu);
  gait::WalkerParts<PreviewPolicies<S>> parts;  // the preview sway's gains are designed here, before the frames
  parts.weight_shift = gait::PreviewSway<S>(fu.com_height());
  REQUIRE(parts.weight_shift.ok());
  gait::Walker<fumanoid::WalkAdaptor<S>, PreviewPolicies<S>> b(fu, {}, parts);
  Listener la, lb;
  double sink = 0.0;
  const auto seen = count_allocations([&] { sink = motion_frames(a, la) + motion_frames(b, lb); });
  INFO("operator new calls " << seen.new_calls << ", Eigen heap allocations " << seen.eigen_mallocs);
  CHECK(seen.none());
  CHECK(std::isfinite(sink));
  CHECK(la.n > 50);
  CHECK(lb.n > 50);
}

TEST_CASE_TEMPLATE("no heap allocation in a walker frame with every stabiliser", S, float, double) {
  const fumanoid::WalkAdaptor<S> fu;
  gait::Walker<fumanoid::WalkAdaptor<S>, AllStabilizers<S>> a(fu);
  Listener la;
  double sink = 0.0;
  const auto seen = count_allocations([&] { sink = frames(a, la); });
  INFO("operator new calls " << seen.new_calls << ", Eigen heap allocations " << seen.eigen_mallocs);
  CHECK(seen.none());
  CHECK(std::isfinite(sink));
  CHECK(la.n > 50);
}

TEST_CASE_TEMPLATE("no heap allocation in the G1's walker frame with its gyro feedback", S, float, double) {
  const unitree_g1::WalkAdaptor<S> g1;
  gait::Walker<unitree_g1::WalkAdaptor<S>, unitree_g1::WalkPolicies<S>> w(g1, unitree_g1::walker_params(g1),
                                                                           unitree_g1::walker_parts<S>());
  Listener l;
  double sink = 0.0;
  const auto seen = count_allocations([&] { sink = frames(w, l); });
  INFO("operator new calls " << seen.new_calls << ", Eigen heap allocations " << seen.eigen_mallocs);
  CHECK(seen.none());
  CHECK(std::isfinite(sink));
  CHECK(l.n > 20);
}
