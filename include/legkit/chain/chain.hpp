// A compile-time joint chain: a variadic list of joint kinds. The DoF count
// (a parallelogram counts once) and every matrix size follow from it.
#pragma once

#include "legkit/chain/joint_kinds.hpp"

#include <array>
#include <cstddef>
#include <tuple>

namespace legkit {

template <class... Joints> struct Chain {
  static_assert(sizeof...(Joints) > 0, "a chain has at least one joint");

  static constexpr std::size_t n_joints = sizeof...(Joints);
  static constexpr int dof = (Joints::dof + ... + 0);

  template <std::size_t I> using joint = std::tuple_element_t<I, std::tuple<Joints...>>;

  /// The kind of each joint, in order.
  static constexpr std::array<JointKind, n_joints> kinds{Joints::kind...};

  /// Index of joint I in q, or -1 for a fixed joint.
  static constexpr std::array<int, n_joints> dof_index = [] {
    std::array<int, n_joints> idx{};
    const std::array<int, n_joints> dofs{Joints::dof...};
    int k = 0;
    for (std::size_t i = 0; i < n_joints; ++i) idx[i] = dofs[i] ? k++ : -1;
    return idx;
  }();

  /// Index of the joint that owns degree of freedom k.
  static constexpr std::array<std::size_t, (dof > 0 ? dof : 1)> joint_of_dof = [] {
    std::array<std::size_t, (dof > 0 ? dof : 1)> j{};
    for (std::size_t i = 0; i < n_joints; ++i)
      if (dof_index[i] >= 0) j[static_cast<std::size_t>(dof_index[i])] = i;
    return j;
  }();
};

template <class T> struct is_chain : std::false_type {};
template <class... J> struct is_chain<Chain<J...>> : std::true_type {};

}  // namespace legkit
