// Writes the FUmanoid MJCF that the harness generates from the library's
// geometry (legkit::sim::fumanoid_mjcf), e.g. to open it in MuJoCo's
// `simulate` viewer:  fumanoid_mjcf > fumanoid.xml [--pendulum]
#include "fumanoid_model.hpp"

#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  legkit::sim::FumanoidModelOptions options;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--pendulum") == 0) {
      options.world.pendulum = legkit::sim::PendulumParams{};
    } else {
      std::fprintf(stderr, "usage: %s [--pendulum] > fumanoid.xml\n", argv[0]);
      return 2;
    }
  }
  const std::string xml = legkit::sim::fumanoid_mjcf({}, options);
  std::fwrite(xml.data(), 1, xml.size(), stdout);
  return 0;
}
