// detail::insert_ranked (core/ranked.hpp), the seed order of solve_ik's
// restarts and of LegIk's LM fallback: after any sequence of insertions the
// list is a permutation of the indices inserted, ascending by key, and equal
// keys keep their insertion order.
#include "legkit/core/ranked.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

TEST_CASE_TEMPLATE("insert_ranked keeps an ascending, stable permutation", S, float, double) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 500; ++trial) {
    std::array<int, 16> order{};
    std::array<S, 16> keys{};
    int count = 0;
    const int n = std::uniform_int_distribution<int>(0, 16)(rng);
    std::vector<S> inserted;
    for (int i = 0; i < n; ++i) {
      // Few distinct values, so that ties are common; now and then +inf (a NaN cost's rank).
      S key = S(std::uniform_int_distribution<int>(0, 5)(rng));
      if (i % 7 == 3) key = std::numeric_limits<S>::infinity();
      inserted.push_back(key);
      legkit::detail::insert_ranked(order, keys, count, i, key);
    }
    REQUIRE(count == n);
    std::vector<int> expected(static_cast<std::size_t>(n));
    std::iota(expected.begin(), expected.end(), 0);
    std::stable_sort(expected.begin(), expected.end(),
                     [&](int a, int b) { return inserted[static_cast<std::size_t>(a)] < inserted[static_cast<std::size_t>(b)]; });
    for (int i = 0; i < n; ++i) {
      CHECK(order[static_cast<std::size_t>(i)] == expected[static_cast<std::size_t>(i)]);
      CHECK(keys[static_cast<std::size_t>(i)] == inserted[static_cast<std::size_t>(expected[static_cast<std::size_t>(i)])]);
    }
  }
}
