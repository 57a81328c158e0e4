// The Unitree G1 on the library's walker in MuJoCo (robots/unitree_g1_walk.hpp,
// walk_runner's WalkRobot::g1): at its pendulum step frequency (1.39 steps/s
// from its leg length, thesis §6.3), a 3 cm lift, open loop (the model has no
// foot load cells), its servos critically damped and torque-limited as in the
// original g1.xml, and its gyro feedback into the hip roll. Perturbed
// (friction ±10 %, start yaw ±2°; its servos have no ticks to offset), seeded.
// In place it steps with little drift; forward it walks as far as its odometry
// says, and without the gyro feedback it does not; it sidesteps and turns
// without a fall, slipping (README, "Porting", step 6).
#include "walk_runner.hpp"

#include "legkit/gait/phase_clock.hpp"

#include <doctest/doctest.h>

#include <cmath>

namespace sim = legkit::sim;

namespace {
sim::WalkSetup g1_setup(std::uint32_t seed, double vx_m_s, double duration_s, double vy_m_s = 0.0,
                        double yaw_rad_s = 0.0) {
  sim::WalkSetup s;
  s.robot = sim::WalkRobot::g1;
  s.params = sim::walk_params(s.robot);
  s.gyro = sim::gyro_feedback(s.robot);
  s.behaviour = sim::constant_walk(legkit::WalkCommand<double>(vx_m_s, vy_m_s, yaw_rad_s));
  s.duration_s = duration_s;
  s.start_x_m = -3.0;  // the field's end line: room for the whole walk
  s.perturb.enabled = true;
  s.perturb.seed = seed;
  s.keep_log = true;
  return s;
}
}  // namespace

TEST_CASE("the G1 on the walker: 20 s of in-place steps, perturbed: no fall, little drift, both feet lifted, IK never clamped") {
  for (const std::uint32_t seed : {1u, 2u}) {
    const sim::WalkSetup s = g1_setup(seed, 0.0, 20.0);
    REQUIRE(s.gyro.has_value());
    const sim::WalkResult r = sim::run_walk(s);
    int lifted[2] = {0, 0};
    for (const auto& row : r.log)
      for (int f = 0; f < 2; ++f) lifted[f] += row.contact[static_cast<std::size_t>(f)] ? 0 : 1;
    const double frames = double(r.log.size());
    MESSAGE("G1 in place, seed " << seed << ": fell " << r.fell << ", " << r.steps << " steps at "
                                 << s.params.steps_per_s << " steps/s, drift " << r.distance_m << " m forward, "
                                 << r.lateral_drift_m << " m sideways, " << r.yaw_drift_rad * 57.29577951
                                 << " deg yaw; a foot in the air in " << lifted[0] / frames << " / "
                                 << lifted[1] / frames << " of the frames; IK clamped in " << r.ik_clamped_frames);
    CHECK(s.params.steps_per_s == doctest::Approx(legkit::gait::pendulum_step_frequency(0.67)).epsilon(0.05));
    CHECK_FALSE(r.fell);
    CHECK_FALSE(r.walker_fallen);
    CHECK(r.steps >= int(0.8 * 20.0 * double(s.params.steps_per_s)) - 6);  // all but the slow start's
    // It creeps forward, 0.29-0.30 m in 20 s on these seeds (the torso offset
    // moved ±1 cm did not change it): bounded here, told in the README.
    CHECK(std::abs(r.distance_m) < 0.5);
    CHECK(std::abs(r.lateral_drift_m) < 0.1);
    CHECK(std::abs(r.yaw_drift_rad) < 0.1);
    for (const int n : lifted) CHECK(n > 0.1 * frames);  // each foot really leaves the ground
    CHECK(r.ik_clamped_frames == 0);
  }
}

TEST_CASE("the G1 walks forward: 5 cm steps for 40 s, perturbed: as far as its odometry says; without the gyro feedback not") {
  for (const std::uint32_t seed : {1u, 2u}) {
    sim::WalkSetup s = g1_setup(seed, 0.05 * double(sim::walk_params(sim::WalkRobot::g1).steps_per_s), 40.0);  // 5 cm steps
    const sim::WalkResult r = sim::run_walk(s);
    MESSAGE("G1 forward, seed " << seed << ": fell " << r.fell << " / " << r.walker_fallen << ", " << r.steps
                                << " steps, walked " << r.distance_m << " m (odometry " << r.odometry.x << " m), "
                                << r.lateral_drift_m << " m sideways, " << r.yaw_drift_rad * 57.29577951 << " deg yaw");
    CHECK_FALSE(r.fell);
    CHECK_FALSE(r.walker_fallen);
    CHECK_FALSE(r.left_field);
    CHECK(r.odometry.x > 1.5);  // the walker stepped on: 40 s less the slow start at ~7 cm/s
    CHECK(r.distance_m > 0.8 * r.odometry.x);
    CHECK(r.distance_m < 1.25 * r.odometry.x);
    CHECK(std::abs(r.lateral_drift_m) < 0.3);
    CHECK(std::abs(r.yaw_drift_rad) < 0.2);
    CHECK(r.ik_clamped_frames == 0);

    s.gyro.reset();  // the same walk without it
    const sim::WalkResult open = sim::run_walk(s);
    MESSAGE("  without the gyro feedback: fell " << open.fell << " / " << open.walker_fallen << ", left the field "
                                                 << open.left_field << ", walked " << open.distance_m << " m in "
                                                 << open.end_time_s << " s");
    CHECK((open.fell || open.walker_fallen || open.distance_m < 0.3 * r.distance_m));
  }
}

TEST_CASE("the G1 sidesteps and turns: 20 s at 5 cm/s sideways, 20 s at 0.3 rad/s, perturbed: no fall, the commanded way") {
  for (const std::uint32_t seed : {1u, 2u}) {
    sim::WalkSetup s = g1_setup(seed, 0.0, 20.0, 0.05, 0.0), t = g1_setup(seed, 0.0, 20.0, 0.0, 0.3);
    s.start_x_m = t.start_x_m = 0.0;  // the centre circle
    const sim::WalkResult side = sim::run_walk(s), turn = sim::run_walk(t);
    MESSAGE("G1 seed " << seed << ": sideways " << side.lateral_drift_m << " m (odometry " << side.odometry.y
                       << " m), forward " << side.distance_m << " m, yaw " << side.yaw_drift_rad * 57.29577951
                       << " deg; turning " << turn.yaw_drift_rad * 57.29577951 << " deg (odometry "
                       << turn.odometry.yaw * 57.29577951 << " deg), moved " << turn.distance_m << " / "
                       << turn.lateral_drift_m << " m");
    for (const sim::WalkResult* r : {&side, &turn}) {
      CHECK_FALSE(r->fell);
      CHECK_FALSE(r->walker_fallen);
      CHECK(r->ik_clamped_frames == 0);
    }
    // It slips: about 40 % of the sideways and 50 % of the turn its odometry says (README).
    CHECK(side.lateral_drift_m > 0.25 * side.odometry.y);
    CHECK(side.lateral_drift_m < 1.25 * side.odometry.y);
    CHECK(std::abs(side.distance_m) < 0.2);
    CHECK(turn.yaw_drift_rad > 0.25 * turn.odometry.yaw);
    CHECK(turn.yaw_drift_rad < 1.25 * turn.odometry.yaw);
    CHECK(std::abs(turn.distance_m) < 0.3);
  }
}
