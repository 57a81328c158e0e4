#include "harness.hpp"

#include <stdexcept>

namespace legkit::sim::detail {

CsvLog::CsvLog(const std::string& path, const Simulation& sim) : file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw std::runtime_error("legkit_sim: cannot write " + path);
  std::fprintf(file_, "time_s,com_x,com_y,com_z,l_sole_x,l_sole_y,l_sole_z,r_sole_x,r_sole_y,r_sole_z,"
                      "l_contact,r_contact,l_force_N,r_force_N");
  for (const char* foot : {"l", "r"})
    for (const char* c : {"bl", "br", "fl", "fr"}) std::fprintf(file_, ",%s_cell_%s_N", foot, c);
  for (const std::string& j : sim.description().joints) std::fprintf(file_, ",target_%s", j.c_str());
  for (const std::string& j : sim.description().joints) std::fprintf(file_, ",q_%s", j.c_str());
  std::fprintf(file_, ",tilt_rad,fallen\n");
}

CsvLog::~CsvLog() {
  if (file_) std::fclose(file_);
}

void CsvLog::row(const Simulation& sim, const Frame& f, bool fallen) {
  const Truth& t = f.truth;
  std::fprintf(file_, "%.4f,%.6f,%.6f,%.6f", f.time_s, t.p_World_com.x(), t.p_World_com.y(), t.p_World_com.z());
  for (const auto& p : t.p_World_sole) std::fprintf(file_, ",%.6f,%.6f,%.6f", p.x(), p.y(), p.z());
  std::fprintf(file_, ",%d,%d,%.3f,%.3f", int(t.contact[0]), int(t.contact[1]), t.normal_force_N[0],
               t.normal_force_N[1]);
  for (const auto* cells : {&f.sensors.left_foot, &f.sensors.right_foot})
    for (double v : cells->load_N) std::fprintf(file_, ",%.3f", v);
  const JointVector& target = sim.commanded();
  const JointVector q = sim.joint_positions();
  for (int j = 0; j < sim.dof(); ++j) std::fprintf(file_, ",%.5f", target(j));
  for (int j = 0; j < sim.dof(); ++j) std::fprintf(file_, ",%.5f", q(j));
  std::fprintf(file_, ",%.4f,%d\n", t.tilt_rad, int(fallen));
}

}  // namespace legkit::sim::detail
