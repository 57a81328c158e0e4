#include <legkit/legkit.hpp>

int main() {
  const auto robot = legkit::fumanoid::make_robot<double>();
  return robot.total_mass > 4.0 ? 0 : 1;
}
