// The Unitree G1 on the library's walker in MuJoCo (robots/unitree_g1_walk.hpp,
// walk_runner's WalkRobot::g1): at its pendulum step frequency (1.44 steps/s
// from its leg length, thesis §6.3) and the FUmanoid's 2 cm lift it takes
// 20 s of in-place steps, open loop (the model has no foot load cells),
// perturbed (friction ±10 %, start yaw ±2°; its servos have no ticks to
// offset), seeded, without a fall or drift — but its feet barely leave the
// ground (printed), and walking forward it falls: its lateral rocking grows
// once steps get long (README, "The Unitree G1 on the walker"). A record of
// where the port stands, not a walk.
#include "walk_runner.hpp"

#include "legkit/gait/phase_clock.hpp"

#include <doctest/doctest.h>

namespace sim = legkit::sim;

TEST_CASE("the G1 on the walker: 20 s of in-place steps, open loop, perturbed: no fall, no drift, IK never clamped") {
  for (const std::uint32_t seed : {1u, 2u}) {
    sim::WalkSetup s;
    s.robot = sim::WalkRobot::g1;
    s.params = sim::walk_params(s.robot);
    s.behaviour = sim::constant_walk(legkit::WalkCommand<double>(0.0, 0.0, 0.0));
    s.duration_s = 20.0;
    s.perturb.enabled = true;
    s.perturb.seed = seed;
    s.keep_log = true;
    const sim::WalkResult r = sim::run_walk(s);
    int lifted[2] = {0, 0};
    for (const auto& row : r.log)
      for (int f = 0; f < 2; ++f) lifted[f] += row.contact[static_cast<std::size_t>(f)] ? 0 : 1;
    MESSAGE("G1 seed " << seed << ": fell " << r.fell << ", " << r.steps << " steps at " << s.params.steps_per_s
                       << " steps/s, drift " << r.distance_m << " m forward, " << r.lateral_drift_m << " m sideways, "
                       << r.yaw_drift_rad * 57.29577951 << " deg yaw; frames with a foot in the air " << lifted[0]
                       << " / " << lifted[1] << "; IK clamped in " << r.ik_clamped_frames << " frames");
    CHECK(s.params.steps_per_s == doctest::Approx(legkit::gait::pendulum_step_frequency(0.67)).epsilon(0.05));
    CHECK_FALSE(r.fell);
    CHECK(r.steps >= int(0.8 * 20.0 * double(s.params.steps_per_s)) - 6);  // all but the slow start's
    CHECK(std::abs(r.distance_m) < 0.1);
    CHECK(std::abs(r.lateral_drift_m) < 0.1);
    CHECK(std::abs(r.yaw_drift_rad) < 0.1);
    CHECK(r.ik_clamped_frames == 0);
  }
}
