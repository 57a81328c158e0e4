// The push test's pendulum (thesis §8.3, Table 8.1): held at its release
// angle, released at a given time, its kinetic energy measured in the
// simulation in the step before its bob first touches the robot; after the
// bob leaves the robot it is caught (held away), so each run is one push.
#pragma once

#include "simulation.hpp"
#include "world.hpp"

#include <array>
#include <limits>

namespace legkit::sim {

class PendulumPusher {
 public:
  enum class State { held, swinging, in_contact, caught };

  /// The model must contain the pendulum (WorldOptions::pendulum).
  PendulumPusher(Simulation& sim, double release_angle_rad, double release_time_s);

  /// Call after every physics step (RunOptions::after_step).
  void update(Simulation& sim);

  [[nodiscard]] State state() const { return state_; }
  [[nodiscard]] bool hit() const { return impact_time_s_ >= 0.0; }
  /// Kinetic energy of the pendulum at impact, J (NaN before the impact).
  [[nodiscard]] double impact_energy_J() const { return impact_energy_J_; }
  [[nodiscard]] double impact_speed_m_s() const { return impact_speed_m_s_; }
  [[nodiscard]] double impact_time_s() const { return impact_time_s_; }
  /// Current kinetic energy of the pendulum, J.
  [[nodiscard]] double kinetic_energy_J(const Simulation& sim) const;

 private:
  void hold(Simulation& sim) const;
  bool bob_touches_robot(const Simulation& sim) const;

  int qadr_ = -1, dofadr_ = -1, bob_geom_ = -1, body_ = -1, floor_geom_ = -1;
  double angle_ = 0.0, release_time_s_ = 0.0;
  State state_ = State::held;
  double last_energy_J_ = 0.0, last_speed_m_s_ = 0.0;
  double impact_energy_J_ = std::numeric_limits<double>::quiet_NaN();
  double impact_speed_m_s_ = std::numeric_limits<double>::quiet_NaN();
  double impact_time_s_ = -1.0;
};

/// Thesis Table 8.1: release angles (deg) and the energies (J) they gave.
inline constexpr std::array<double, 4> thesis_push_angles_deg{41.0, 53.0, 69.0, 90.0};
inline constexpr std::array<double, 4> thesis_push_energies_J{1.0, 1.5, 2.5, 3.5};

}  // namespace legkit::sim
