// Compile-time loops over a chain's joints: the body of the loop is
// instantiated once per joint index, so each joint kind gets its own code.
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

/// On an algorithm that runs a compile-time loop over the chain: everything
/// it calls is inlined into it, so the loop becomes one straight-line body
/// (at -O2 GCC otherwise keeps a call per joint step and per 3×3 product,
/// which cost the FUmanoid leg's FK about a third of its time; see
/// scripts/bench-report). Calls into libm (sincos) stay calls.
/// Off under the sanitizers: flattening their instrumented code makes g++
/// spend tens of minutes on one test file (the ASan build of CI), and the
/// attribute changes no result, only inlining.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LEGKIT_SANITIZED_BUILD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define LEGKIT_SANITIZED_BUILD 1
#endif
#endif
#if (defined(__GNUC__) || defined(__clang__)) && !defined(LEGKIT_SANITIZED_BUILD)
#define LEGKIT_FLATTEN __attribute__((flatten))
#else
#define LEGKIT_FLATTEN
#endif
/// On a function that must stay a call (e.g. FK below the CoM pass, where
/// inlining it made the compiler spill; chain/forward_kinematics.hpp).
#if defined(__GNUC__) || defined(__clang__)
#define LEGKIT_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define LEGKIT_NOINLINE __declspec(noinline)
#else
#define LEGKIT_NOINLINE
#endif

namespace legkit::detail {

template <std::size_t I> using index_c = std::integral_constant<std::size_t, I>;

/// Calls f(index_c<0>{}), ..., f(index_c<N-1>{}) in order.
template <std::size_t N, class F> constexpr void static_for(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) { (f(index_c<I>{}), ...); }
  (std::make_index_sequence<N>{});
}

/// Calls f(index_c<N-1>{}), ..., f(index_c<0>{}) in order.
template <std::size_t N, class F> constexpr void static_for_reverse(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) { (f(index_c<N - 1 - I>{}), ...); }
  (std::make_index_sequence<N>{});
}

}  // namespace legkit::detail
