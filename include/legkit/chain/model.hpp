// Model (immutable numbers of a chain, prepared once from its geometry) and
// Data (the workspace the algorithms fill), as in Pinocchio. Both fixed-size:
// nothing allocates after construction.
#pragma once

#include "legkit/chain/chain.hpp"
#include "legkit/chain/geometry.hpp"
#include "legkit/core/pose.hpp"
#include "legkit/core/rotation.hpp"

namespace legkit {
namespace detail {

/// Which components of a placement's translation are nonzero, classified
/// once when the model is built: most placements are offsets along one
/// axis, and FK then adds one scaled column instead of a 3×3 product.
enum class Translation : unsigned char { zero, x, y, z, general };

/// One joint's numbers in the form the algorithms use.
template <class S> struct JointModel {
  Mat3<S> R0 = Mat3<S>::Identity();  ///< placement rotation (or DH: unused)
  Vec3<S> p0 = Vec3<S>::Zero();      ///< placement translation
  bool R0_is_identity = true;        ///< skip a 3×3 product when the placement only translates
  bool p0_is_zero = true;            ///< skip the translation when the joint sits at its parent's origin
  Translation p0_kind = Translation::zero;  ///< p0's nonzero components (zero iff p0_is_zero)
  Vec3<S> bar = Vec3<S>::Zero();     ///< parallelogram bar vector
  S dh_theta{}, dh_d{}, dh_r{}, dh_cos_alpha{1}, dh_sin_alpha{};
  S mass{};
  Vec3<S> mass_com = Vec3<S>::Zero();  ///< mass·com, the body's first moment in its frame
  bool has_mass = false;               ///< skip massless bodies in the CoM pass
  bool com_at_origin = true;           ///< skip the rotation of a CoM at the frame origin
  S bar_mass{};
  Vec3<S> bar_com = Vec3<S>::Zero();
};

/// The joint's fixed placement (rotation and translation) from its Origin, in
/// whichever form the Origin holds it (chain/origin.hpp).
template <class S, class G> void set_placement(JointModel<S>& j, const Origin<G>& o) noexcept {
  const Mat3<double> R0 = origin_rotation<double>(o);  // formed in double whatever S is
  j.R0_is_identity = true;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      j.R0(r, c) = S(R0(r, c));
      j.R0_is_identity = j.R0_is_identity && R0(r, c) == (r == c ? 1.0 : 0.0);
    }
  j.p0 = origin_translation<S>(o);
  j.p0_is_zero = o.x == G(0) && o.y == G(0) && o.z == G(0);
  const bool nx = !(o.x == G(0)), ny = !(o.y == G(0)), nz = !(o.z == G(0));
  j.p0_kind = j.p0_is_zero        ? Translation::zero
              : nx && !ny && !nz  ? Translation::x
              : !nx && ny && !nz  ? Translation::y
              : !nx && !ny && nz  ? Translation::z
                                  : Translation::general;
}

}  // namespace detail

/// Invariant: masses are >= 0 and lower <= upper for every degree of freedom.
template <class Chain_, class Scalar_> class Model {
 public:
  using Chain = Chain_;
  using Scalar = Scalar_;
  static constexpr int dof = Chain_::dof;
  static constexpr std::size_t n_joints = Chain_::n_joints;
  using Configuration = Vec<Scalar_, dof>;

  /// Builds the model from a geometry of any scalar type (e.g. double numbers
  /// for a float or autodiff model).
  template <class G> explicit Model(const ChainGeometry<Chain_, G>& g) {
    using std::cos; using std::sin;
    const auto S = [](const G& v) { return Scalar_(static_cast<double>(detail::value_of(v))); };
    base_mass = S(g.base.mass);
    base_com = Vec3<Scalar_>(S(g.base.com[0]), S(g.base.com[1]), S(g.base.com[2]));
    total_mass = base_mass;
    for (std::size_t i = 0; i < n_joints; ++i) {
      const JointGeometry<G>& jg = g.joints[i];
      detail::JointModel<Scalar_>& j = joints[i];
      detail::set_placement(j, jg.origin);
      j.bar = Vec3<Scalar_>(S(jg.bar[0]), S(jg.bar[1]), S(jg.bar[2]));
      j.dh_theta = S(jg.dh.theta);
      j.dh_d = S(jg.dh.d);
      j.dh_r = S(jg.dh.r);
      j.dh_cos_alpha = cos(S(jg.dh.alpha));
      j.dh_sin_alpha = sin(S(jg.dh.alpha));
      j.mass = S(jg.body.mass);
      j.mass_com = j.mass * Vec3<Scalar_>(S(jg.body.com[0]), S(jg.body.com[1]), S(jg.body.com[2]));
      j.has_mass = jg.body.mass != G(0);
      j.com_at_origin = jg.body.com[0] == G(0) && jg.body.com[1] == G(0) && jg.body.com[2] == G(0);
      // Only a parallelogram has bars that turn on their own.
      const bool has_bars = Chain_::kinds[i] == JointKind::parallelogram;
      j.bar_mass = has_bars ? S(jg.bar_body.mass) : Scalar_(0);
      j.bar_com = Vec3<Scalar_>(S(jg.bar_body.com[0]), S(jg.bar_body.com[1]), S(jg.bar_body.com[2]));
      total_mass += j.mass + j.bar_mass;
      const int k = Chain_::dof_index[i];
      if (k >= 0) {
        q_lower(k) = S(jg.limits.lower);
        q_upper(k) = S(jg.limits.upper);
      }
    }
    // The mass each joint carries (its own bars included) depends on no q.
    Scalar_ m_distal(0);
    for (std::size_t i = n_joints; i-- > 0;) {
      m_distal += joints[i].mass + joints[i].bar_mass;
      subtree_mass[i] = m_distal;
    }
  }

  std::array<detail::JointModel<Scalar_>, n_joints> joints{};
  Scalar_ base_mass{};
  Vec3<Scalar_> base_com = Vec3<Scalar_>::Zero();
  Scalar_ total_mass{};
  std::array<Scalar_, n_joints> subtree_mass{};  ///< mass carried by joint i (bodies i.., bars i..)
  Configuration q_lower = Configuration::Zero();
  Configuration q_upper = Configuration::Zero();

  /// q clamped into the joint limits (NaN entries become the limit midpoint;
  /// with an unbounded side, 0 clamped into the limits, never NaN).
  Configuration clamp(const Configuration& q) const noexcept {
    Configuration out;
    for (int k = 0; k < dof; ++k) {
      const bool bounded = detail::is_finite(q_lower(k)) && detail::is_finite(q_upper(k));
      const Scalar_ mid = bounded ? Scalar_(0.5) * (q_lower(k) + q_upper(k))
                                  : detail::clamp(Scalar_(0), q_lower(k), q_upper(k));
      out(k) = detail::is_finite(q(k)) ? detail::clamp(q(k), q_lower(k), q_upper(k)) : mid;
    }
    return out;
  }

  bool within_limits(const Configuration& q, const Scalar_& slack = Scalar_(0)) const noexcept {
    for (int k = 0; k < dof; ++k)
      if (!(q(k) >= q_lower(k) - slack && q(k) <= q_upper(k) + slack)) return false;
    return true;
  }
};

/// Workspace of the algorithms; all quantities are expressed in the chain's
/// base frame. Filled by forward_kinematics(); read by everything after it.
template <class Chain_, class Scalar_> struct Data {
  static constexpr std::size_t n_joints = Chain_::n_joints;
  static constexpr int dof = Chain_::dof;

  std::array<Pose<Scalar_>, n_joints> X_BaseBody{};      ///< pose of each joint's distal frame
  std::array<Vec3<Scalar_>, n_joints> axis{};            ///< unit joint axis (DoF joints)
  std::array<Vec3<Scalar_>, n_joints> p_axis{};          ///< a point on the joint axis
  std::array<Scalar_, n_joints> cos_q{};                 ///< parallelograms: cos, sign·sin of q
  std::array<Scalar_, n_joints> sin_q{};
  std::array<Vec3<Scalar_>, n_joints> p_com_bar{};       ///< parallelograms: the bars' CoM (after center_of_mass())
  std::array<Vec3<Scalar_>, n_joints> subtree_moment{};  ///< Σ m·p of the mass joint i carries (after center_of_mass())
  Vec3<Scalar_> p_com = Vec3<Scalar_>::Zero();           ///< chain CoM (after com())

  /// The tip: the last joint's distal frame.
  const Pose<Scalar_>& X_BaseTip() const { return X_BaseBody[n_joints - 1]; }
};

}  // namespace legkit
