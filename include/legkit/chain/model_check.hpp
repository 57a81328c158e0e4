// Validation of the chain models' numbers, once, after construction (as the
// policies' check()): a calibration file with a NaN length, a negative mass,
// limits out of order or a placement that is not a rotation is refused with a
// reason value instead of giving NaN or wrong kinematics at run time.
// Cost: O(number of joints), a few compares each.
#pragma once

#include "legkit/chain/biped.hpp"
#include "legkit/chain/humanoid.hpp"
#include "legkit/core/policy_status.hpp"

namespace legkit {
namespace detail {

/// Largest |x| accepted for lengths (m) and masses (kg): beyond it a number
/// is a unit or parsing error (a 1 km leg, a 1000 t robot), not a robot.
inline constexpr double model_magnitude_max = 1e3;
/// Smallest total mass (kg) of a chain with mass, and of a whole robot: 1 mg.
inline constexpr double model_mass_min = 1e-6;

template <class S> void check_body(ConfigChecker& c, S mass, const Vec3<S>& com, const char* mass_field,
                                   const char* com_field) noexcept {
  // A subnormal mass is no body's (and 1/m of a sum of them overflows): refused like a 1000 t one.
  c.finite(mass, mass_field).require(mass >= S(0), ConfigError::negative, mass_field);
  c.bounded(mass, model_magnitude_max, mass_field);
  c.require(all_finite(com), ConfigError::not_finite, com_field);
  c.require(com.cwiseAbs().maxCoeff() <= S(model_magnitude_max), ConfigError::magnitude, com_field);
}

template <class Chain_, class Scalar_> void check_model(ConfigChecker& c, const Model<Chain_, Scalar_>& m) noexcept {
  // Model stores first moments m·c; a body's CoM is finite iff its moment is.
  check_body(c, m.base_mass, m.base_com, "base.mass", "base.com");
  for (std::size_t i = 0; i < Model<Chain_, Scalar_>::n_joints; ++i) {
    const auto& j = m.joints[i];
    c.require(is_rotation(j.R0.template cast<double>(), 1e-5), ConfigError::out_of_range, "joints[].origin (rotation)");
    c.require(all_finite(j.p0), ConfigError::not_finite, "joints[].origin (translation)");
    c.require(j.p0.cwiseAbs().maxCoeff() <= Scalar_(model_magnitude_max), ConfigError::magnitude,
              "joints[].origin (translation)");
    c.require(all_finite(j.bar), ConfigError::not_finite, "joints[].bar");
    c.require(j.bar.cwiseAbs().maxCoeff() <= Scalar_(model_magnitude_max), ConfigError::magnitude, "joints[].bar");
    c.require(std::isfinite(double(j.dh_theta)) && std::isfinite(double(j.dh_d)) && std::isfinite(double(j.dh_r)) &&
                  std::isfinite(double(j.dh_cos_alpha)) && std::isfinite(double(j.dh_sin_alpha)),
              ConfigError::not_finite, "joints[].dh");
    c.require(std::abs(double(j.dh_d)) <= model_magnitude_max && std::abs(double(j.dh_r)) <= model_magnitude_max,
              ConfigError::magnitude, "joints[].dh");
    check_body(c, j.mass, j.mass_com, "joints[].body.mass", "joints[].body.com");
    check_body(c, j.bar_mass, j.bar_com, "joints[].bar_body.mass", "joints[].bar_body.com");
  }
  for (int k = 0; k < Model<Chain_, Scalar_>::dof; ++k) {
    // ±inf is an explicitly unbounded joint (clamp and the solvers handle it); NaN is not.
    c.require(!std::isnan(double(m.q_lower(k))) && !std::isnan(double(m.q_upper(k))), ConfigError::not_finite,
              "joints[].limits");
    c.require(m.q_lower(k) <= m.q_upper(k), ConfigError::unordered, "joints[].limits");
  }
  // 0 is a kinematics-only chain (zero CoM Jacobian); below 1 mg the CoM and its
  // Jacobian divide by a number that is a unit error, not a robot.
  c.finite(m.total_mass, "total_mass")
      .require(m.total_mass == Scalar_(0) || double(m.total_mass) >= model_mass_min, ConfigError::magnitude,
               "total_mass");
}

template <class G>
void check_inertial(ConfigChecker& c, const Inertial<G>& b, const char* mass_field, const char* com_field) noexcept {
  check_body(c, double(value_of(b.mass)),
             Vec3<double>(double(value_of(b.com[0])), double(value_of(b.com[1])), double(value_of(b.com[2]))),
             mass_field, com_field);
}

}  // namespace detail

/// A chain's numbers as given (before a Model is built from them): what the
/// Model check below cannot see once a placement was formed, chiefly origins
/// that are no rotation (origin_rotation() makes those the identity).
template <class Chain_, class G>
[[nodiscard]] ConfigCheck check(const ChainGeometry<Chain_, G>& g) noexcept {
  detail::ConfigChecker c;
  detail::check_inertial(c, g.base, "base.mass", "base.com");
  for (std::size_t i = 0; i < Chain_::n_joints; ++i) {
    const JointGeometry<G>& j = g.joints[i];
    const bool uses_origin = !(Chain_::kinds[i] == JointKind::dh_revolute || Chain_::kinds[i] == JointKind::dh_prismatic);
    if (uses_origin) {
      const bool finite_p = std::isfinite(double(detail::value_of(j.origin.x))) &&
                            std::isfinite(double(detail::value_of(j.origin.y))) &&
                            std::isfinite(double(detail::value_of(j.origin.z)));
      c.require(finite_p, ConfigError::not_finite, "joints[].origin (translation)");
      c.require(origin_is_valid(j.origin), ConfigError::out_of_range, "joints[].origin (rotation)");
    }
    detail::check_inertial(c, j.body, "joints[].body.mass", "joints[].body.com");
    if (Chain_::kinds[i] == JointKind::parallelogram)
      detail::check_inertial(c, j.bar_body, "joints[].bar_body.mass", "joints[].bar_body.com");
    if (Chain_::dof_index[i] >= 0) {
      const double lo = double(detail::value_of(j.limits.lower)), hi = double(detail::value_of(j.limits.upper));
      c.require(!std::isnan(lo) && !std::isnan(hi), ConfigError::not_finite, "joints[].limits");
      c.require(lo <= hi, ConfigError::unordered, "joints[].limits");
    }
  }
  // Everything else (the DH numbers, magnitudes, masses' sum) is checked on the Model.
  return c.result();
}

/// The numbers of one chain: finite placements (rotations proper), bodies with
/// finite mass >= 0 and CoM, limits not NaN and lower <= upper (±inf allowed:
/// unbounded), magnitudes below 1e3 (m, kg).
template <class Chain_, class Scalar_>
[[nodiscard]] ConfigCheck check(const Model<Chain_, Scalar_>& m) noexcept {
  detail::ConfigChecker c;
  detail::check_model(c, m);
  return c.result();
}

/// Both legs, the upper body, and a total mass > 0 (the whole-robot CoM divides by it).
template <class LegChain_, class Scalar_>
[[nodiscard]] ConfigCheck check(const Biped<LegChain_, Scalar_>& robot) noexcept {
  detail::ConfigChecker c;
  detail::check_model(c, robot.left);
  detail::check_model(c, robot.right);
  detail::check_body(c, robot.upper_mass, robot.upper_com, "upper_body.mass", "upper_body.com");
  c.magnitude(robot.total_mass, detail::model_mass_min, 2 * detail::model_magnitude_max, "total_mass");
  return c.result();
}

/// Every chain of the tree, the pelvis, and a total mass > 0.
template <class Chains_, class Scalar_>
[[nodiscard]] ConfigCheck check(const Humanoid<Chains_, Scalar_>& robot) noexcept {
  detail::ConfigChecker c;
  robot.for_each_part([&](const auto& model, int) { detail::check_model(c, model); });
  detail::check_body(c, robot.pelvis_mass, robot.pelvis_com, "pelvis.mass", "pelvis.com");
  c.magnitude(robot.total_mass, detail::model_mass_min, 8 * detail::model_magnitude_max, "total_mass");
  return c.result();
}

}  // namespace legkit
