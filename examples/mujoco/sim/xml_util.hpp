// Small MJCF-writing helpers: numbers with full double precision, so the
// generated model reproduces the library's geometry to the last bit.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdio>
#include <string>

namespace legkit::sim::detail {

inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string vec(double a, double b, double c) { return num(a) + " " + num(b) + " " + num(c); }
inline std::string vec(const Eigen::Vector3d& v) { return vec(v.x(), v.y(), v.z()); }
inline std::string vec(const std::array<double, 3>& v) { return vec(v[0], v[1], v[2]); }

}  // namespace legkit::sim::detail
