// Runs one whole-robot operation (or one of its chains alone) N times on the
// 64 cycled whole-robot configurations of bench/whole_robots.hpp, for
// counting its instructions under valgrind (scripts/bench-report
// --instructions: the difference of two run lengths, so start-up cancels).
// Usage: legkit_robot_ops biped|humanoid|leg|right_leg|waist|limbI fumanoid|op3|g1 double|float N
#include "../whole_robots.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace legkit;
using namespace legkit::bench;

namespace {

// Each operation in a function of its own, as at a user's call site.
template <class B, class D, class Q>
[[gnu::noinline]] auto biped_com(const B& robot, D& data, const Q& ql, const Q& qr) {
  return center_of_mass(robot, data, ql, qr).x();
}
template <class H, class D, class Q> [[gnu::noinline]] auto humanoid_com(const H& robot, D& data, const Q& q) {
  return center_of_mass(robot, data, q).x();
}
template <class M, class D, class Q> [[gnu::noinline]] auto chain_com(const M& model, D& data, const Q& q) {
  return center_of_mass(model, data, q).x();
}

volatile double sink = 0;

template <class R, class S, int Part> int run_part(long n) {
  const auto robot = R::template humanoid<S>();
  const auto& model = part_model<Part>(robot);
  Data<typename std::remove_cvref_t<decltype(model)>::Chain, S> data;
  const auto qs = part_configurations<R, S, Part>();
  for (long i = 0; i < n; ++i) sink = sink + double(chain_com(model, data, qs[std::size_t(i % kRobotConfigs)]));
  return 0;
}

template <class R, class S> int run(const std::string& op, long n) {
  using H = HumanoidOf<R, S>;
  const auto qs = robot_configurations<R, S>();
  if (op == "humanoid") {
    const auto robot = R::template humanoid<S>();
    HumanoidData<typename H::Chains, S> data;
    for (long i = 0; i < n; ++i) sink = sink + double(humanoid_com(robot, data, qs[std::size_t(i % kRobotConfigs)]));
    return 0;
  }
  if (op == "biped") {
    if constexpr (R::has_biped) {
      const auto robot = R::template biped<S>();
      using Leg = typename H::Chains::Leg;
      BipedData<Leg, S> data;
      const auto ql = part_configurations<R, S, -1>(), qr = part_configurations<R, S, -3>();
      for (long i = 0; i < n; ++i) {
        const auto k = std::size_t(i % kRobotConfigs);
        sink = sink + double(biped_com(robot, data, ql[k], qr[k]));
      }
      return 0;
    }
    return 2;
  }
  if (op == "leg") return run_part<R, S, -1>(n);
  if (op == "right_leg") return run_part<R, S, -3>(n);
  if (op == "waist") return run_part<R, S, -2>(n);
  int rc = 2;
  detail::static_for<H::n_limbs>([&](auto I) {
    constexpr int i = int(decltype(I)::value);
    if (op == "limb" + std::to_string(i)) rc = run_part<R, S, i>(n);
  });
  return rc;
}

template <class S> int run_robot(const std::string& robot, const std::string& op, long n) {
  if (robot == "fumanoid") return run<Fumanoid, S>(op, n);
  if (robot == "op3") return run<Op3, S>(op, n);
  if (robot == "g1") return run<G1, S>(op, n);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s biped|humanoid|leg|right_leg|waist|limbI fumanoid|op3|g1 double|float N\n", argv[0]);
    return 2;
  }
  const std::string op = argv[1], robot = argv[2], scalar = argv[3];
  const long n = std::atol(argv[4]);
  const int rc = scalar == "float" ? run_robot<float>(robot, op, n) : run_robot<double>(robot, op, n);
  if (rc != 0) std::fprintf(stderr, "unknown operation, robot or scalar\n");
  return rc;
}
