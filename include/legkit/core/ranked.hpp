// Fixed-storage ranking for the IK solvers' seed orders (numeric_ik.hpp's
// restarts, leg_ik_six_dof.hpp's LM fallback): insertion into a list kept
// ascending by a key. No allocation; N is the list's capacity.
#pragma once

#include <array>
#include <cstddef>

namespace legkit::detail {

/// Inserts `index` with `key` into the first `count` entries of (order,
/// keys), kept ascending by key (equal keys keep their insertion order), and
/// counts it. The caller keeps count < N.
template <class S, std::size_t N>
void insert_ranked(std::array<int, N>& order, std::array<S, N>& keys, int& count, int index, const S& key) noexcept {
  auto at = static_cast<std::size_t>(count++);
  for (; at > 0 && keys[at - 1] > key; --at) {
    order[at] = order[at - 1];
    keys[at] = keys[at - 1];
  }
  order[at] = index;
  keys[at] = key;
}

}  // namespace legkit::detail
