// Counts every heap allocation of the test binary that links allocation_counter.cpp, so that a
// test can prove a hot path allocates nothing. operator new (libstdc++) and Eigen's dynamic
// storage (aligned_malloc → std::malloc) both end in the C allocator, so the count is taken there:
// the binary interposes glibc's malloc, calloc, realloc and the aligned variants.
#pragma once

#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

namespace rovsim::test_support {

// False where the C allocator cannot be interposed (not glibc): tests should skip.
bool counts_allocations();

// Allocations (every malloc, calloc, realloc, memalign, posix_memalign, aligned_alloc, valloc
// call) made by this process so far.
long allocation_count();

// Keeps the optimiser from removing an allocation whose result is otherwise unused (GCC and Clang
// may drop a new/delete or malloc/free pair that nothing observes).
inline void escape(const void* p) {
  asm volatile("" : : "g"(p) : "memory");
}

// Proves the counter sees each way a hot path could reach the heap: a new-expression, a
// std::vector and a dynamic Eigen vector each move the count. Call it from the no-allocation test
// of each binary, so a counter that silently counts nothing cannot make that test pass.
inline void expect_counter_sees_new_vector_and_eigen() {
  long before = allocation_count();
  double* raw = new double[16];
  escape(raw);
  EXPECT_GT(allocation_count(), before) << "operator new[] not counted";
  delete[] raw;

  before = allocation_count();
  std::vector<double> vector(16);
  escape(vector.data());
  EXPECT_GT(allocation_count(), before) << "std::vector not counted";

  before = allocation_count();
  Eigen::VectorXd dynamic = Eigen::VectorXd::Ones(16);
  escape(dynamic.data());
  EXPECT_GT(allocation_count(), before) << "Eigen::VectorXd (aligned_malloc) not counted";

  before = allocation_count();
  dynamic.resize(64);  // Eigen reallocates: free + aligned_malloc
  escape(dynamic.data());
  EXPECT_GT(allocation_count(), before) << "Eigen::VectorXd resize not counted";
}

}  // namespace rovsim::test_support
