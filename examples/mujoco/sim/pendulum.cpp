#include "pendulum.hpp"

#include <cmath>
#include <stdexcept>

namespace legkit::sim {

PendulumPusher::PendulumPusher(Simulation& sim, double release_angle_rad, double release_time_s)
    : angle_(release_angle_rad), release_time_s_(release_time_s) {
  const mjModel* m = sim.model();
  const int j = mj_name2id(m, mjOBJ_JOINT, pendulum_joint_name);
  bob_geom_ = mj_name2id(m, mjOBJ_GEOM, pendulum_bob_geom_name);
  body_ = mj_name2id(m, mjOBJ_BODY, pendulum_body_name);
  floor_geom_ = mj_name2id(m, mjOBJ_GEOM, floor_geom_name);
  if (j < 0 || bob_geom_ < 0 || body_ < 0)
    throw std::runtime_error("legkit_sim: the model has no pendulum (WorldOptions::pendulum)");
  qadr_ = m->jnt_qposadr[j];
  dofadr_ = m->jnt_dofadr[j];
  hold(sim);
  mj_forward(sim.model(), sim.data());
}

void PendulumPusher::hold(Simulation& sim) const {
  sim.data()->qpos[qadr_] = angle_;
  sim.data()->qvel[dofadr_] = 0.0;
}

double PendulumPusher::kinetic_energy_J(const Simulation& sim) const {
  // The pendulum is its own kinematic tree: its joint-space inertia is one
  // diagonal entry of MuJoCo's mass matrix (bob and rod about the hinge).
  const double I = sim.data()->qM[sim.model()->dof_Madr[dofadr_]];
  const double w = sim.data()->qvel[dofadr_];
  return 0.5 * I * w * w;
}

bool PendulumPusher::bob_touches_robot(const Simulation& sim) const {
  const mjData* d = sim.data();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int other = c.geom1 == bob_geom_ ? c.geom2 : (c.geom2 == bob_geom_ ? c.geom1 : -1);
    if (other >= 0 && other != floor_geom_ && sim.model()->geom_bodyid[other] != body_) return true;
  }
  return false;
}

void PendulumPusher::update(Simulation& sim) {
  switch (state_) {
    case State::held:
      if (sim.time() >= release_time_s_) {
        state_ = State::swinging;
      } else {
        hold(sim);
      }
      break;
    case State::swinging:
      // mj_step detected contacts at the start of the step just taken: the
      // energy one step earlier is the energy the bob arrived with.
      if (bob_touches_robot(sim)) {
        state_ = State::in_contact;
        impact_energy_J_ = last_energy_J_;
        impact_speed_m_s_ = last_speed_m_s_;
        impact_time_s_ = sim.time();
      }
      break;
    case State::in_contact:
      if (!bob_touches_robot(sim)) state_ = State::caught;
      break;
    case State::caught:
      hold(sim);
      break;
  }
  last_energy_J_ = kinetic_energy_J(sim);
  const mjtNum* c = sim.model()->body_ipos + 3 * body_;  // bob centre in the pendulum frame
  const double L = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  last_speed_m_s_ = std::abs(sim.data()->qvel[dofadr_]) * L;
}

}  // namespace legkit::sim
