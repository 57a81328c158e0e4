#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace legkit::sim {

void Report::line(const std::string& s) {
  std::printf("%s\n", s.c_str());
  std::fflush(stdout);
  md << s << "\n";
}

bool replace_block(const std::string& file, const std::string& text, const std::string& name) {
  std::ifstream in(file);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", file.c_str());
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  std::string doc = ss.str();
  const std::string open = "<!-- " + name + ":begin -->", close = "<!-- " + name + ":end -->";
  const std::size_t a = doc.find(open), b = doc.find(close);
  if (a == std::string::npos || b == std::string::npos || b < a) {
    std::fprintf(stderr, "%s has no %s ... %s block\n", file.c_str(), open.c_str(), close.c_str());
    return false;
  }
  doc.replace(a + open.size(), b - a - open.size(), "\n" + text);
  std::ofstream out(file);
  if (!(out << doc)) {
    std::fprintf(stderr, "cannot write %s\n", file.c_str());
    return false;
  }
  std::printf("README block %s rewritten in %s\n", name.c_str(), file.c_str());
  return true;
}

double Stats::mean() const {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / double(v.size());
}
double Stats::min() const { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }
double Stats::max() const { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }
double Stats::median() const {
  if (v.empty()) return 0.0;
  std::vector<double> c = v;
  std::sort(c.begin(), c.end());
  return c[c.size() / 2];
}
double Stats::mean_abs() const {
  double s = 0.0;
  for (double x : v) s += std::abs(x);
  return v.empty() ? 0.0 : s / double(v.size());
}
double Stats::max_abs() const {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace legkit::sim
