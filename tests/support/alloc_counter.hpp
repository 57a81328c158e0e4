// The two witnesses of the real-time tests' "no heap allocation" (CONTRIBUTING:
// real time): a counting global operator new, and Eigen's EIGEN_RUNTIME_NO_MALLOC
// check routed to a counter (eigen_assert is compiled out under -DNDEBUG).
// Include it FIRST (before any Eigen or legkit header: it defines eigen_assert)
// and in exactly ONE source file of a test executable: it replaces the global
// operator new. It also registers a test that both witnesses really count.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

namespace legkit::testing {
inline std::atomic<long> g_new_calls{0};
inline std::atomic<long> g_eigen_mallocs{0};
}  // namespace legkit::testing

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x)                                     \
  do {                                                      \
    if (!(x)) ++::legkit::testing::g_eigen_mallocs;         \
  } while (false)

#include <Eigen/Core>
#include <doctest/doctest.h>

// The replacements pair malloc with free; GCC 12 cannot see that once they are
// inlined into std::allocator and warns (a false positive).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t n) {
  ++legkit::testing::g_new_calls;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++legkit::testing::g_new_calls;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace legkit::testing {

/// Heap allocations seen while `work()` ran: by operator new and by Eigen.
struct Allocations {
  long new_calls = 0;
  long eigen_mallocs = 0;
  [[nodiscard]] bool none() const { return new_calls == 0 && eigen_mallocs == 0; }
};

template <class F> Allocations count_allocations(F&& work) {
  const long new_before = g_new_calls.load();
  const long eigen_before = g_eigen_mallocs.load();
  Eigen::internal::set_is_malloc_allowed(false);
  work();
  Eigen::internal::set_is_malloc_allowed(true);
  return {g_new_calls.load() - new_before, g_eigen_mallocs.load() - eigen_before};
}

}  // namespace legkit::testing

// A witness that cannot see an allocation would make every no-allocation test pass.
TEST_CASE("the allocation witnesses count: a dynamic Eigen matrix and a std::vector") {
  Eigen::MatrixXd m;
  std::vector<int>* v = nullptr;
  const auto seen = legkit::testing::count_allocations([&] {
    m.resize(8, 8);
    v = new std::vector<int>(10);
  });
  CHECK(seen.eigen_mallocs >= 1);
  CHECK(seen.new_calls >= 2);  // the vector object and its buffer
  CHECK(m.size() + static_cast<Eigen::Index>(v->size()) == 74);
  delete v;
}
