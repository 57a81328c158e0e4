// The walker frame (gait/walker.hpp) on the FUmanoid and the OP3, float and
// double, with fuzzed parameters and a fuzzed stream of frames: times (NaN,
// backwards, jumps), load cells, IMU, commands, start/stop/reset calls.
// Oracles (the README's promises): every joint target finite and inside the
// robot's limits, invalid parameters hold the stance and say so, step
// progress in [0, 1], odometry and tilt finite, no more events than the frame holds.
#include "fuzz_support.hpp"
#include "legkit/gait/walker.hpp"
#include "legkit/robots/fumanoid_walk.hpp"
#include "legkit/robots/op3_walk.hpp"

namespace {

template <class R> void walk(legkit::fuzz::Input& in) {
  using S = typename R::Scalar;
  static const R robot{};  // built once: the adaptors' stance search is not what is fuzzed
  legkit::gait::WalkerParams<S> p;
  if (in.flag()) p.steps_per_s = in.number<S>(0.5, 8.0);
  if (in.flag()) p.lift_m = in.number<S>(0.0, 0.05);
  if (in.flag()) p.slow_start_steps = std::uint32_t(in.integer(0, 6));
  if (in.flag()) p.sync_window = in.number<S>(0.0, 1.0);
  if (in.flag()) p.max_wait = in.number<S>(0.0, 2.0);
  if (in.flag()) p.stance_widening_m = in.number<S>(-0.02, 0.05);
  if (in.flag()) p.torso_offset_x_m = in.number<S>(-0.03, 0.03);
  if (in.flag()) p.max_frame_dt_s = in.number<S>(0.001, 0.5);
  p.synchronise = in.flag();
  legkit::gait::Walker<R> w(robot, p);
  const bool valid = p.valid();
  legkit::SensorReadings<S> s;
  s.imu.accel_m_s2 = legkit::Vec3<S>(S(0), S(0), legkit::gravity_v<S>);
  double t = 0.0;
  for (int k = 0; k < 400 && !in.empty(); ++k) {
    const int op = in.integer(0, 15);
    if (op == 0) w.start();
    if (op == 1) w.stop();
    if (op == 2 && in.flag()) w.reset();
    if (op <= 5) w.set_command({in.number<S>(-0.5, 0.5), in.number<S>(-0.2, 0.2), in.number<S>(-1.5, 1.5)});
    t = in.flag() ? in.number<double>(-10.0, 1e3) : t + 0.01;
    s.time_s = t;
    if (in.flag())
      for (auto* foot : {&s.left_foot, &s.right_foot})
        for (S& c : foot->load_N) c = in.number<S>(-2.0, 30.0);
    if (in.flag()) {
      s.imu.gyro_rad_s = in.vector<S, 3>(-3.0, 3.0);
      s.imu.accel_m_s2 = in.vector<S, 3>(-20.0, 20.0);
      s.imu.roll_rad = in.number<S>(-1.0, 1.0);
      s.imu.pitch_rad = in.number<S>(-1.0, 1.0);
    }
    const auto f = w.update(s);
    for (int j = 0; j < R::dof; ++j)
      LEGKIT_FUZZ_REQUIRE(std::isfinite(f.q(j)) && f.q(j) >= robot.lower()(j) && f.q(j) <= robot.upper()(j));
    LEGKIT_FUZZ_REQUIRE(f.n_events <= f.max_events);
    LEGKIT_FUZZ_REQUIRE(f.step_progress >= S(0) && f.step_progress <= S(1));
    LEGKIT_FUZZ_REQUIRE(std::isfinite(f.odometry.x) && std::isfinite(f.odometry.y) && std::isfinite(f.odometry.yaw));
    LEGKIT_FUZZ_REQUIRE(f.tilt_rad.allFinite());
    if (!valid) {
      // No walking; a fall the IMU reports is still reported (the state may be fallen).
      LEGKIT_FUZZ_REQUIRE(!f.report.config_valid && (f.state == legkit::gait::WalkerState::standing ||
                                                     f.state == legkit::gait::WalkerState::fallen));
      LEGKIT_FUZZ_REQUIRE(f.q == robot.stance());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  legkit::fuzz::Input in(data, size);
  switch (in.integer(0, 3)) {
    case 0: walk<legkit::fumanoid::WalkAdaptor<double>>(in); break;
    case 1: walk<legkit::fumanoid::WalkAdaptor<float>>(in); break;
    case 2: walk<legkit::op3::WalkAdaptor<double>>(in); break;
    default: walk<legkit::op3::WalkAdaptor<float>>(in); break;
  }
  return 0;
}
