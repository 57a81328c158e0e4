// One whole walker frame (legkit/gait/walker.hpp): tilt estimate and fall
// check, foot contact for both feet, the command filter (a new command every
// fifth frame, as at the thesis' 20 commands/s) and the speed limiter at step
// boundaries, every oscillator, the stabiliser slot, both legs' closed-form
// IK in nearest mode and the limit clamp — for the FUmanoid, the OP3 and the
// G1 (its gyro feedback, its IK closed form plus Newton steps), float and
// double. The walker really walks: the load cells follow its steps.
// Target: <= 2 us a frame here (thesis: 5 ms on a 1 GHz Cortex-A8).
#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>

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

namespace {

/// Every stabiliser of legkit/stabilize/ in the slot (issue 10: still <= 2 us).
template <class S> struct AllStabilizers : legkit::gait::DefaultPolicies<S> {
  using Stabilizer = legkit::stabilize::StabilizerSum<
      legkit::stabilize::AnkleStrategy<S>, legkit::stabilize::HipStrategy<S>, legkit::stabilize::TiltReduction<S>,
      legkit::stabilize::ArmSwing<S>, legkit::stabilize::VFootPlacement<S>, legkit::stabilize::CapturePointStepping<S>,
      legkit::stabilize::SagittalAnkleStrategy<S>, legkit::stabilize::GyroFeedback<S>>;
};

/// The walker with its default parameters and parts...
template <class Robot, class Policies> struct Setup {
  static legkit::gait::Walker<Robot, Policies> walker(const Robot& robot) {
    return legkit::gait::Walker<Robot, Policies>(robot);
  }
};
/// ... and the G1's with its own (its step frequency and lift, its gyro feedback).
template <class S> struct Setup<legkit::unitree_g1::WalkAdaptor<S>, legkit::unitree_g1::WalkPolicies<S>> {
  static auto walker(const legkit::unitree_g1::WalkAdaptor<S>& robot) {
    return legkit::gait::Walker<legkit::unitree_g1::WalkAdaptor<S>, legkit::unitree_g1::WalkPolicies<S>>(
        robot, legkit::unitree_g1::walker_params(robot), legkit::unitree_g1::walker_parts<S>());
  }
};

template <class Robot, class Policies = legkit::gait::DefaultPolicies<typename Robot::Scalar>>
void BM_WalkerFrame(benchmark::State& state) {
  using S = typename Robot::Scalar;
  const Robot robot;
  auto walker = Setup<Robot, Policies>::walker(robot);
  legkit::SensorReadings<S> s;
  s.imu.accel_m_s2 = legkit::Vec3<S>(S(0), S(0), legkit::gravity_v<S>);
  walker.start();
  long k = 0;
  bool left_up = false;
  for (auto _ : state) {
    s.time_s = 0.01 * double(k);
    for (S& c : s.left_foot.load_N) c = left_up ? S(0.3) : S(12);
    for (S& c : s.right_foot.load_N) c = left_up ? S(12) : S(0.3);
    if (k % 5 == 0) walker.set_command({S(0.2), S(0.02), S(0.1)});
    const auto f = walker.update(s);
    benchmark::DoNotOptimize(f.q.data());
    // The swing foot is in the air from 10 % to 90 % of its step.
    left_up = f.swing == legkit::Side::left && f.step_progress > S(0.1) && f.step_progress < S(0.9);
    if (f.swing == legkit::Side::right && f.step_progress > S(0.1) && f.step_progress < S(0.9)) {
      for (S& c : s.right_foot.load_N) c = S(0.3);
    }
    ++k;
  }
  state.counters["steps"] = double(walker.steps());
}

BENCHMARK_TEMPLATE(BM_WalkerFrame, legkit::fumanoid::WalkAdaptor<double>)->Name("Walker/frame/fumanoid/double");
BENCHMARK_TEMPLATE(BM_WalkerFrame, legkit::fumanoid::WalkAdaptor<float>)->Name("Walker/frame/fumanoid/float");
BENCHMARK_TEMPLATE(BM_WalkerFrame, legkit::op3::WalkAdaptor<double>)->Name("Walker/frame/op3/double");
BENCHMARK_TEMPLATE(BM_WalkerFrame, legkit::op3::WalkAdaptor<float>)->Name("Walker/frame/op3/float");
BENCHMARK_TEMPLATE(BM_WalkerFrame, legkit::fumanoid::WalkAdaptor<double>, AllStabilizers<double>)
    ->Name("Walker/frame/fumanoid_all_stabilizers/double");
BENCHMARK_TEMPLATE(BM_WalkerFrame, legkit::fumanoid::WalkAdaptor<float>, AllStabilizers<float>)
    ->Name("Walker/frame/fumanoid_all_stabilizers/float");
BENCHMARK_TEMPLATE(BM_WalkerFrame, legkit::unitree_g1::WalkAdaptor<double>, legkit::unitree_g1::WalkPolicies<double>)
    ->Name("Walker/frame/g1/double");
BENCHMARK_TEMPLATE(BM_WalkerFrame, legkit::unitree_g1::WalkAdaptor<float>, legkit::unitree_g1::WalkPolicies<float>)
    ->Name("Walker/frame/g1/float");

}  // namespace
