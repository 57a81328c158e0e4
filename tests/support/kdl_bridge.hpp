// The same chain built as a KDL::Chain, as an independent implementation for
// tests and the peer in benchmarks. A parallelogram becomes two KDL joints on
// parallel axes, the second scaled by -1 (thesis §5.2's FK model); expand()
// and contract() map between legkit's q/Jacobian and KDL's.
#pragma once

#include "legkit/chain/model.hpp"
#include "legkit/core/static_for.hpp"

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include <vector>

namespace legkit::testing {

struct KdlChain {
  KDL::Chain chain;
  std::vector<int> dof_of_joint;  ///< for each KDL joint, the legkit DoF it belongs to
  std::vector<int> segments_to_body;  ///< KDL segment count up to legkit joint i's distal frame

  template <class Derived> KDL::JntArray expand(const Eigen::MatrixBase<Derived>& q) const {
    KDL::JntArray out(static_cast<unsigned>(dof_of_joint.size()));
    for (std::size_t i = 0; i < dof_of_joint.size(); ++i) out(static_cast<unsigned>(i)) = static_cast<double>(q(dof_of_joint[i]));
    return out;
  }

  /// legkit's 6×N Jacobian from KDL's: the columns of coupled joints add up.
  template <int N> Mat<double, 6, N> contract(const KDL::Jacobian& J) const {
    Mat<double, 6, N> out = Mat<double, 6, N>::Zero();
    for (std::size_t i = 0; i < dof_of_joint.size(); ++i)
      for (int r = 0; r < 6; ++r) out(r, dof_of_joint[i]) += J(static_cast<unsigned>(r), static_cast<unsigned>(i));
    return out;
  }
};

inline KDL::Frame to_kdl(const Pose<double>& X) {
  return KDL::Frame(KDL::Rotation(X.R(0, 0), X.R(0, 1), X.R(0, 2), X.R(1, 0), X.R(1, 1), X.R(1, 2),
                                  X.R(2, 0), X.R(2, 1), X.R(2, 2)),
                    KDL::Vector(X.p.x(), X.p.y(), X.p.z()));
}

inline Pose<double> from_kdl(const KDL::Frame& F) {
  Pose<double> X;
  for (int r = 0; r < 3; ++r) {
    X.p(r) = F.p(r);
    for (int c = 0; c < 3; ++c) X.R(r, c) = F.M(r, c);
  }
  return X;
}

namespace detail {
inline KDL::Joint::JointType rot_type(Axis a) {
  return a == Axis::X ? KDL::Joint::RotX : a == Axis::Y ? KDL::Joint::RotY : KDL::Joint::RotZ;
}
inline KDL::Joint::JointType trans_type(Axis a) {
  return a == Axis::X ? KDL::Joint::TransX : a == Axis::Y ? KDL::Joint::TransY : KDL::Joint::TransZ;
}
}  // namespace detail

/// Builds the KDL chain from a legkit model (its prepared numbers are the
/// geometry, so this works for any calibration).
template <class Chain_> KdlChain make_kdl_chain(const Model<Chain_, double>& model) {
  KdlChain out;
  legkit::detail::static_for<Chain_::n_joints>([&](auto I) {
    constexpr std::size_t i = decltype(I)::value;
    using Joint = typename Chain_::template joint<i>;
    const auto& j = model.joints[i];
    const int k = Chain_::dof_index[i];
    const KDL::Frame placement = to_kdl(Pose<double>{j.R0, j.p0});
    const auto add = [&](KDL::Joint joint, const KDL::Frame& tip, int dof) {
      out.chain.addSegment(KDL::Segment(joint, tip));
      if (joint.getType() != KDL::Joint::None) out.dof_of_joint.push_back(dof);
    };
    if constexpr (Joint::kind == JointKind::fixed) {
      add(KDL::Joint(KDL::Joint::None), placement, -1);
    } else if constexpr (Joint::kind == JointKind::revolute) {
      add(KDL::Joint(KDL::Joint::None), placement, -1);
      add(KDL::Joint("", detail::rot_type(Joint::axis), Joint::sign), KDL::Frame::Identity(), k);
    } else if constexpr (Joint::kind == JointKind::prismatic) {
      add(KDL::Joint(KDL::Joint::None), placement, -1);
      add(KDL::Joint("", detail::trans_type(Joint::axis), Joint::sign), KDL::Frame::Identity(), k);
    } else if constexpr (Joint::kind == JointKind::parallelogram) {
      add(KDL::Joint(KDL::Joint::None), placement, -1);
      add(KDL::Joint("", detail::rot_type(Joint::axis), Joint::sign),
          KDL::Frame(KDL::Vector(j.bar.x(), j.bar.y(), j.bar.z())), k);
      add(KDL::Joint("", detail::rot_type(Joint::axis), -Joint::sign), KDL::Frame::Identity(), k);
    } else if constexpr (Joint::kind == JointKind::dh_revolute) {
      const double alpha = std::atan2(j.dh_sin_alpha, j.dh_cos_alpha);
      // KDL's Segment takes the tip frame at q = 0, offset included.
      add(KDL::Joint("", KDL::Joint::RotZ, 1.0, j.dh_theta), KDL::Frame::DH(j.dh_r, alpha, j.dh_d, j.dh_theta), k);
    } else {  // dh_prismatic
      const double alpha = std::atan2(j.dh_sin_alpha, j.dh_cos_alpha);
      add(KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Rotation::RotZ(j.dh_theta)), -1);
      add(KDL::Joint("", KDL::Joint::TransZ, 1.0, j.dh_d), KDL::Frame::DH(j.dh_r, alpha, j.dh_d, 0.0), k);
    }
    out.segments_to_body.push_back(static_cast<int>(out.chain.getNrOfSegments()));
  });
  return out;
}

}  // namespace legkit::testing
