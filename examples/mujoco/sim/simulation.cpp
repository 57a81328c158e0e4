#include "simulation.hpp"

#include "servo.hpp"
#include "world.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace legkit::sim {
namespace {

mjModel* load_from_memory(const std::string& xml, const std::string& name) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const std::string file = name + ".xml";
  if (mj_makeEmptyFileVFS(&vfs, file.c_str(), static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("legkit_sim: cannot create the in-memory model file " + file);
  const int i = mj_findFileVFS(&vfs, file.c_str());
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[i]));
  char error[1024] = "";
  mjModel* m = mj_loadXML(file.c_str(), &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (!m) throw std::runtime_error("legkit_sim: MuJoCo could not load " + file + ": " + error);
  return m;
}

}  // namespace

Simulation::Simulation(RobotDescription description) : desc_(std::move(description)) {
  m_ = load_from_memory(desc_.mjcf, desc_.name);
  d_ = mj_makeData(m_);
  const auto need = [&](int id, const std::string& what) {
    if (id < 0) throw std::runtime_error("legkit_sim: model " + desc_.name + " has no " + what);
    return id;
  };
  torso_ = need(mj_name2id(m_, mjOBJ_BODY, desc_.torso_body.c_str()), "body " + desc_.torso_body);
  floor_geom_ = need(mj_name2id(m_, mjOBJ_GEOM, floor_geom_name), std::string("geom ") + floor_geom_name);
  for (int f = 0; f < 2; ++f)
    foot_[f] = need(mj_name2id(m_, mjOBJ_BODY, desc_.foot_bodies[f].c_str()), "body " + desc_.foot_bodies[f]);
  const int n = dof();
  if (n > max_joints) throw std::runtime_error("legkit_sim: more than 32 joints");
  if (!desc_.servo_torque_limits_Nm.empty() && desc_.servo_torque_limits_Nm.size() != desc_.joints.size())
    throw std::runtime_error("legkit_sim: servo_torque_limits_Nm needs one limit per joint of " + desc_.name);
  commanded_ = JointVector::Zero(n);
  zero_offset_ = JointVector::Zero(n);
  q_lower_ = JointVector::Zero(n);
  q_upper_ = JointVector::Zero(n);
  for (int k = 0; k < n; ++k) {
    const std::string& jn = desc_.joints[k];
    const int j = need(mj_name2id(m_, mjOBJ_JOINT, jn.c_str()), "joint " + jn);
    qadr_.push_back(m_->jnt_qposadr[j]);
    dofadr_.push_back(m_->jnt_dofadr[j]);
    int act = -1;
    for (int a = 0; a < m_->nu; ++a)
      if (m_->actuator_trntype[a] == mjTRN_JOINT && m_->actuator_trnid[2 * a] == j) act = a;
    act_.push_back(need(act, "actuator for joint " + jn));
    if (desc_.servo_damping_ratio > 0.0) {  // bias = −kp·q − kv·q̇ (a general affine actuator's biasprm[2])
      const double kp = m_->actuator_gainprm[mjNGAIN * act];
      m_->actuator_biasprm[mjNBIAS * act + 2] =
          -2.0 * desc_.servo_damping_ratio * std::sqrt(kp * m_->dof_M0[m_->jnt_dofadr[j]]);
    }
    if (!desc_.servo_torque_limits_Nm.empty()) {
      const double limit = desc_.servo_torque_limits_Nm[static_cast<std::size_t>(k)];
      if (!(limit > 0.0) || !std::isfinite(limit))
        throw std::runtime_error("legkit_sim: torque limit of joint " + jn + " is not a positive number");
      m_->actuator_forcelimited[act] = 1;
      m_->actuator_forcerange[2 * act] = -limit;
      m_->actuator_forcerange[2 * act + 1] = limit;
    }
    q_lower_(k) = m_->jnt_limited[j] ? m_->jnt_range[2 * j] : -mjPI;
    q_upper_(k) = m_->jnt_limited[j] ? m_->jnt_range[2 * j + 1] : mjPI;
  }
  // Joint equalities q1 = poly(q2): the parallelograms' coupled hinges.
  for (int e = 0; e < m_->neq; ++e) {
    if (m_->eq_type[e] != mjEQ_JOINT || m_->eq_obj2id[e] < 0) continue;
    Coupling c{m_->jnt_qposadr[m_->eq_obj1id[e]], m_->jnt_qposadr[m_->eq_obj2id[e]], {}};
    for (int i = 0; i < 5; ++i) c.poly[static_cast<std::size_t>(i)] = m_->eq_data[mjNEQDATA * e + i];
    couplings_.push_back(c);
  }
  for (auto& foot : load_adr_) foot.fill(-1);
  std::mt19937 rng(desc_.load_cells.seed);
  std::uniform_int_distribution<int> offset(desc_.load_cells.offset_min_counts, desc_.load_cells.offset_max_counts);
  for (std::size_t f = 0; f < 2; ++f)
    for (std::size_t c = 0; c < 4; ++c) {
      const std::string& s = desc_.load_cell_sensors[f][c];
      if (s.empty()) continue;
      const int id = need(mj_name2id(m_, mjOBJ_SENSOR, s.c_str()), "sensor " + s);
      load_adr_[f][c] = m_->sensor_adr[id];
      offsets_N_[f][c] = offset(rng) * desc_.load_cells.newton_per_count();
    }
  if (!desc_.gyro_sensor.empty())
    gyro_adr_ = m_->sensor_adr[need(mj_name2id(m_, mjOBJ_SENSOR, desc_.gyro_sensor.c_str()), desc_.gyro_sensor)];
  if (!desc_.accel_sensor.empty())
    accel_adr_ = m_->sensor_adr[need(mj_name2id(m_, mjOBJ_SENSOR, desc_.accel_sensor.c_str()), desc_.accel_sensor)];
}

Simulation::~Simulation() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

int Simulation::body(const char* name) const { return mj_name2id(m_, mjOBJ_BODY, name); }
int Simulation::geom(const char* name) const { return mj_name2id(m_, mjOBJ_GEOM, name); }

void Simulation::set_joint_positions(const JointVector& q) {
  for (int k = 0; k < dof(); ++k) d_->qpos[qadr_[static_cast<std::size_t>(k)]] = q(k);
  for (const Coupling& c : couplings_) {
    const double x = d_->qpos[c.qadr_master];
    double y = 0.0, xp = 1.0;
    for (double a : c.poly) {
      y += a * xp;
      xp *= x;
    }
    d_->qpos[c.qadr_dependent] = y;
  }
}

void Simulation::lowest_foot_point(double& z) const {
  z = 1e9;
  for (int g = 0; g < m_->ngeom; ++g) {
    const int b = m_->geom_bodyid[g];
    if (b != foot_[0] && b != foot_[1]) continue;
    if (m_->geom_contype[g] == 0 && m_->geom_conaffinity[g] == 0) continue;
    const mjtNum* p = d_->geom_xpos + 3 * g;
    const mjtNum* R = d_->geom_xmat + 9 * g;
    const mjtNum* s = m_->geom_size + 3 * g;
    if (m_->geom_type[g] == mjGEOM_BOX) {
      for (int c = 0; c < 8; ++c) {
        const double sx = (c & 1) ? s[0] : -s[0], sy = (c & 2) ? s[1] : -s[1], sz = (c & 4) ? s[2] : -s[2];
        z = std::min(z, p[2] + R[6] * sx + R[7] * sy + R[8] * sz);
      }
    } else {
      z = std::min(z, p[2] - m_->geom_rbound[g]);
    }
  }
}

void Simulation::reset(const JointVector& q, double x, double y, double yaw, double clearance_m) {
  mj_resetData(m_, d_);
  const int root_q = m_->jnt_qposadr[m_->body_jntadr[torso_]];
  d_->qpos[root_q + 0] = x;
  d_->qpos[root_q + 1] = y;
  d_->qpos[root_q + 2] = 1.0;
  d_->qpos[root_q + 3] = std::cos(0.5 * yaw);
  d_->qpos[root_q + 4] = 0.0;
  d_->qpos[root_q + 5] = 0.0;
  d_->qpos[root_q + 6] = std::sin(0.5 * yaw);
  set_joint_positions(q);
  mj_kinematics(m_, d_);
  double z_low = 0.0;
  lowest_foot_point(z_low);
  d_->qpos[root_q + 2] = 1.0 - z_low + clearance_m;
  standing_height_ = d_->qpos[root_q + 2];
  mju_zero(d_->qvel, m_->nv);
  commanded_ = JointVector::Zero(dof());
  for (int k = 0; k < dof(); ++k) commanded_(k) = q(k);
  command(commanded_);
  mj_forward(m_, d_);
}

void Simulation::command(const JointVector& q_target) {
  for (int k = 0; k < dof() && k < q_target.size(); ++k) {
    if (!std::isfinite(q_target(k))) continue;
    const double q = std::clamp(quantise(q_target(k), desc_.command_resolution_rad), q_lower_(k), q_upper_(k));
    commanded_(k) = q;
    d_->ctrl[act_[static_cast<std::size_t>(k)]] = q + zero_offset_(k);
  }
}

void Simulation::set_servo_zero_offsets(const JointVector& offsets_rad) {
  if (offsets_rad.size() != dof()) throw std::runtime_error("legkit_sim: zero offsets need one value per joint");
  zero_offset_ = offsets_rad;
  command(commanded_);
}

void Simulation::scale_friction(double factor) {
  for (int g = 0; g < m_->ngeom; ++g) m_->geom_friction[3 * g] *= factor;
}

void Simulation::scale_servo_speed(double factor) {
  for (int dof_adr : dofadr_) m_->dof_damping[dof_adr] /= factor;
}

void Simulation::step() { mj_step(m_, d_); }

SensorReadings<double> Simulation::sensors() const {
  SensorReadings<double> s;
  s.time_s = d_->time;
  const double npc = desc_.load_cells.newton_per_count();
  const double max_counts = double((1 << desc_.load_cells.adc_bits) - 1);
  for (std::size_t f = 0; f < 2; ++f) {
    FootLoadCells<double>& cells = f == 0 ? s.left_foot : s.right_foot;
    for (std::size_t c = 0; c < 4; ++c) {
      if (load_adr_[f][c] < 0) continue;
      const double counts = std::clamp(std::round((offsets_N_[f][c] + d_->sensordata[load_adr_[f][c]]) / npc), 0.0,
                                       max_counts);
      cells.load_N[c] = counts * npc;
    }
  }
  if (gyro_adr_ >= 0) {
    for (int i = 0; i < 3; ++i) s.imu.gyro_rad_s(i) = d_->sensordata[gyro_adr_ + i];
  } else {  // body angular velocity (cvel: rotation first), into the torso frame
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d_->xmat + 9 * torso_);
    Eigen::Map<const Eigen::Vector3d> w(d_->cvel + 6 * torso_);
    s.imu.gyro_rad_s = R.transpose() * w;
  }
  if (accel_adr_ >= 0) {
    for (int i = 0; i < 3; ++i) s.imu.accel_m_s2(i) = d_->sensordata[accel_adr_ + i];
  } else {
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d_->xmat + 9 * torso_);
    s.imu.accel_m_s2 = R.transpose() * Eigen::Vector3d(0.0, 0.0, -m_->opt.gravity[2]);
  }
  // Attitude as an IMU without a filter would give it: from the specific force.
  const double fx = s.imu.accel_m_s2.x(), fy = s.imu.accel_m_s2.y(), fz = s.imu.accel_m_s2.z();
  s.imu.roll_rad = std::atan2(fy, fz);
  s.imu.pitch_rad = std::atan2(-fx, std::sqrt(fy * fy + fz * fz));
  return s;
}

JointVector Simulation::joint_positions() const {
  JointVector q = JointVector::Zero(dof());
  for (int k = 0; k < dof(); ++k) q(k) = d_->qpos[qadr_[static_cast<std::size_t>(k)]];
  return q;
}

JointVector Simulation::joint_positions_measured() const {
  JointVector q = joint_positions() - zero_offset_;
  for (int k = 0; k < dof(); ++k) q(k) = quantise(q(k), desc_.command_resolution_rad);
  return q;
}

Truth Simulation::truth() const {
  Truth t;
  t.p_World_com = Eigen::Map<const Eigen::Vector3d>(d_->subtree_com + 3 * torso_);
  t.p_World_torso = Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * torso_);
  t.R_World_torso = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->xmat + 9 * torso_);
  for (std::size_t f = 0; f < 2; ++f) {
    const int b = foot_[f];
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d_->xmat + 9 * b);
    t.p_World_sole[f] = Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * b) + R * desc_.p_Foot_sole[f];
    t.R_World_sole[f] = R;
  }
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const int other = c.geom1 == floor_geom_ ? c.geom2 : (c.geom2 == floor_geom_ ? c.geom1 : -1);
    if (other < 0) continue;
    for (std::size_t f = 0; f < 2; ++f)
      if (m_->geom_bodyid[other] == foot_[f]) {
        mjtNum force[6];
        mj_contactForce(m_, d_, i, force);
        t.contact[f] = true;
        t.normal_force_N[f] += force[0];
      }
  }
  t.tilt_rad = std::acos(std::clamp(t.R_World_torso(2, 2), -1.0, 1.0));
  t.fallen = t.tilt_rad > desc_.fall.max_tilt_rad ||
             t.p_World_torso.z() < desc_.fall.min_height_fraction * standing_height_;
  return t;
}

}  // namespace legkit::sim
