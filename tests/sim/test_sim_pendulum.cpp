// The push test's pendulum (thesis §8.3): 1.5 m, 250 g, released from 41°,
// 53°, 69°, 90°; its kinetic energy when it first touches the torso,
// measured in the simulation, matches Table 8.1 (1.0, 1.5, 2.5, 3.5 J)
// within 10%, and the robot standing there is pushed sideways.
#include "fumanoid_poser.hpp"
#include "harness.hpp"
#include "pendulum.hpp"
#include "robots.hpp"

#include <doctest/doctest.h>

#include <numbers>

using namespace legkit;

TEST_CASE("pendulum energy at impact matches thesis Table 8.1 within 10%") {
  const fumanoid::RobotGeometry<double> g{};
  for (std::size_t i = 0; i < sim::thesis_push_angles_deg.size(); ++i) {
    const double angle = sim::thesis_push_angles_deg[i] * std::numbers::pi / 180.0;
    CAPTURE(sim::thesis_push_angles_deg[i]);
    sim::FumanoidModelOptions mo;
    sim::PendulumParams p;
    // Sideways onto the torso's left side (the collision box), 0.45 m above the ground.
    p.p_World_impact = Eigen::Vector3d(mo.torso_box_centre_m.x(), mo.torso_box_half_m.y(), 0.45);
    p.push_dir = Eigen::Vector3d(0.0, -1.0, 0.0);
    mo.world.pendulum = p;
    sim::Simulation s(sim::fumanoid_description(g, mo));
    sim::FumanoidPoser poser(g);
    const sim::JointVector stance = poser.stance();
    s.reset(stance);
    sim::PendulumPusher pusher(s, angle, 0.5);
    sim::RunOptions opt;
    opt.duration_s = 2.5;
    opt.stop_on_fall = false;
    opt.after_step = [&](sim::Simulation& sim) { pusher.update(sim); };
    double com_y_min = 1e9;
    auto hold = [&](const sim::Frame& f) {
      com_y_min = std::min(com_y_min, f.truth.p_World_com.y());
      return stance;
    };
    const sim::RunReport r = sim::run(s, hold, opt);
    const double E = pusher.impact_energy_J();
    const double E_paper = p.bob_mass_kg * 9.80665 * p.length_m * (1.0 - std::cos(angle));
    MESSAGE(sim::thesis_push_angles_deg[i] << "°: impact at " << pusher.impact_time_s() << " s, " << E << " J ("
            << pusher.impact_speed_m_s() * 3.6 << " km/h); Table 8.1: " << sim::thesis_push_energies_J[i]
            << " J; m·g·L·(1 − cos θ) = " << E_paper << " J; CoM pushed to y = " << com_y_min << " m, fell "
            << r.fell);
    REQUIRE(pusher.hit());
    // Relative errors (doctest::Approx would add an absolute scale of 1).
    // Note: the thesis' 1.0 J at 41° is itself 9.8% above m·g·L·(1 − cos θ).
    CHECK(std::abs(E - sim::thesis_push_energies_J[i]) / sim::thesis_push_energies_J[i] <= 0.10);
    CHECK(std::abs(E - E_paper) / E_paper <= 0.01);  // the simulation keeps the swing's energy
    CHECK(com_y_min < -0.002);                            // the robot was pushed towards −y
  }
}
