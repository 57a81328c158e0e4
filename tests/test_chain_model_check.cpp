// Model validation (chain/model_check.hpp): the reference robots' numbers pass;
// each kind of corrupted number, put into each joint of each reference leg, is
// refused with its reason, by the geometry check and by the model check; a
// massless Biped is refused and its CoM stays finite (issue 13, finding 10).
#include "legkit/chain/model_check.hpp"
#include "legkit/robots/fumanoid.hpp"
#include "legkit/robots/op3.hpp"
#include "legkit/robots/unitree_g1.hpp"

#include <doctest/doctest.h>

#include <limits>

using namespace legkit;

namespace {

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_v = std::numeric_limits<double>::infinity();

/// One corruption of joint i: what it does and the reasons the two checks must give.
struct Corruption {
  const char* what;
  void (*apply)(JointGeometry<double>&);
  bool needs_dof;                       ///< only joints with a degree of freedom have limits
  ConfigError geometry_error, model_error;
};

const Corruption corruptions[] = {
    {"NaN length", [](JointGeometry<double>& j) { j.origin.x = nan_v; }, false, ConfigError::not_finite,
     ConfigError::not_finite},
    {"1 km length", [](JointGeometry<double>& j) { j.origin.z = 1e3 + 1.0; }, false, ConfigError::none,
     ConfigError::magnitude},
    {"not a rotation (2 I)",
     [](JointGeometry<double>& j) { j.origin = Origin<double>::from_matrix(0.0, 0.0, 0.0, {2, 0, 0, 0, 2, 0, 0, 0, 2}); },
     false, ConfigError::out_of_range, ConfigError::none /* the model holds the identity instead */},
    {"negative mass", [](JointGeometry<double>& j) { j.body.mass = -0.1; }, false, ConfigError::negative,
     ConfigError::negative},
    {"infinite CoM", [](JointGeometry<double>& j) {
       j.body.mass = 0.1;
       j.body.com[1] = inf_v;
     }, false, ConfigError::not_finite, ConfigError::not_finite},
    {"limits out of order", [](JointGeometry<double>& j) { j.limits = {0.5, -0.5}; }, true, ConfigError::unordered,
     ConfigError::unordered},
    {"NaN limit", [](JointGeometry<double>& j) { j.limits.upper = nan_v; }, true, ConfigError::not_finite,
     ConfigError::not_finite},
    {"unbounded joint (±inf limits: allowed)", [](JointGeometry<double>& j) { j.limits = {-inf_v, inf_v}; }, true,
     ConfigError::none, ConfigError::none},
};

template <class Chain, class S> void corrupt_every_joint(const ChainGeometry<Chain, double>& good, const char* robot) {
  REQUIRE(check(good).ok());
  REQUIRE(check(Model<Chain, S>(good)).ok());
  for (std::size_t i = 0; i < Chain::n_joints; ++i) {
    if (Chain::kinds[i] == JointKind::dh_revolute || Chain::kinds[i] == JointKind::dh_prismatic) continue;
    for (const Corruption& c : corruptions) {
      if (c.needs_dof && Chain::dof_index[i] < 0) continue;
      ChainGeometry<Chain, double> g = good;
      c.apply(g.joints[i]);
      const ConfigCheck from_geometry = check(g);
      const ConfigCheck from_model = check(Model<Chain, S>(g));
      INFO(robot << " joint " << i << ": " << c.what << " -> geometry: " << to_string(from_geometry.error) << " ("
                 << from_geometry.field << "), model: " << to_string(from_model.error) << " (" << from_model.field
                 << ")");
      CHECK(from_geometry.error == c.geometry_error);
      CHECK(from_model.error == c.model_error);
    }
  }
}

}  // namespace

TEST_CASE_TEMPLATE("the reference robots' models pass their check", S, float, double) {
  CHECK(check(fumanoid::make_robot<S>()).ok());
  CHECK(check(op3::make_robot<S>()).ok());
  CHECK(check(fumanoid::make_humanoid<S>()).ok());
  CHECK(check(op3::make_humanoid<S>()).ok());
  CHECK(check(unitree_g1::make_humanoid<S>()).ok());
}

TEST_CASE_TEMPLATE("every corrupted number in every joint is refused with its reason", S, float, double) {
  for (const Side s : {Side::left, Side::right}) {
    corrupt_every_joint<fumanoid::LegChain, S>(fumanoid::leg_geometry<double>(s), "FUmanoid");
    corrupt_every_joint<op3::LegChain, S>(op3::leg_geometry<double>(s), "OP3");
    corrupt_every_joint<unitree_g1::LegChain, S>(unitree_g1::leg_geometry<double>(s), "G1");
  }
}

TEST_CASE_TEMPLATE("a massless Biped is refused and its CoM and CoM Jacobians stay finite", S, float, double) {
  auto left = op3::leg_geometry<double>(Side::left), right = op3::leg_geometry<double>(Side::right);
  for (auto* g : {&left, &right}) {
    g->base.mass = 0.0;
    for (auto& j : g->joints) j.body.mass = 0.0;
  }
  const Biped<op3::LegChain, S> robot(left, right, Inertial<double>{});
  const ConfigCheck c = check(robot);
  CHECK(c.error == ConfigError::not_positive);
  CHECK(std::string(c.field) == "total_mass");
  BipedData<op3::LegChain, S> data;
  const Vec<S, 6> q = Vec<S, 6>::Constant(S(0.1));
  CHECK(center_of_mass(robot, data, q, q).allFinite());
  Mat<S, 3, 6> Jl, Jr;
  com_jacobian(robot, data, Jl, Jr);
  CHECK((Jl.allFinite() && Jr.allFinite()));
  // A negative upper body is refused before the sum is looked at.
  const Biped<op3::LegChain, S> negative(op3::leg_geometry<double>(Side::left), op3::leg_geometry<double>(Side::right),
                                         Inertial<double>{-1.0, {0.0, 0.0, 0.0}});
  CHECK(check(negative).error == ConfigError::negative);
}

TEST_CASE_TEMPLATE("a parallelogram bar of absurd length is refused (found by fuzz_chain)", S, float, double) {
  auto g = fumanoid::leg_geometry<double>(Side::left);
  bool found = false;
  for (std::size_t i = 0; i < fumanoid::LegChain::n_joints; ++i)
    if (fumanoid::LegChain::kinds[i] == JointKind::parallelogram) {
      auto bad = g;
      bad.joints[i].bar[1] = -std::numeric_limits<double>::max();
      CHECK(check(Model<fumanoid::LegChain, S>(bad)).error ==
            (std::is_same_v<S, float> ? ConfigError::not_finite : ConfigError::magnitude));
      found = true;
    }
  CHECK(found);
}

// fuzz_chain: a chain of subnormal masses passed check() and its CoM Jacobian was
// inf/NaN (1/total_mass overflows). Now a subnormal mass and a total below 1 mg are
// refused; a massless chain is accepted and its CoM Jacobian is zero.
TEST_CASE_TEMPLATE("subnormal and milligram masses are refused; a massless chain is kinematics only", S, float,
                   double) {
  using Chain = fumanoid::LegChain;
  const auto good = fumanoid::leg_geometry<double>(Side::left);
  const auto with_masses = [&](double m) {
    auto g = good;
    g.base.mass = m;
    for (auto& j : g.joints) j.body.mass = j.bar_body.mass = m;
    return g;
  };
  const double subnormal = 8.0 * double(std::numeric_limits<S>::denorm_min());
  const ConfigCheck tiny = check(Model<Chain, S>(with_masses(subnormal)));
  CHECK(tiny.error == ConfigError::magnitude);
  CHECK(std::string(tiny.field) == "base.mass");
  const ConfigCheck milligram = check(Model<Chain, S>(with_masses(1e-8)));
  CHECK(milligram.error == ConfigError::magnitude);
  CHECK(std::string(milligram.field) == "total_mass");
  CHECK(check(Model<Chain, S>(with_masses(1e-3))).ok());

  const Model<Chain, S> massless(with_masses(0.0));
  REQUIRE(check(massless).ok());
  Data<Chain, S> data;
  Mat<S, 3, Chain::dof> J = Mat<S, 3, Chain::dof>::Constant(std::numeric_limits<S>::quiet_NaN());  // every entry written
  const Vec<S, Chain::dof> q = Vec<S, Chain::dof>::Constant(S(0.2));
  CHECK(com_jacobian(massless, data, q, J).allFinite());
  CHECK(J.cwiseAbs().maxCoeff() == S(0));
}
