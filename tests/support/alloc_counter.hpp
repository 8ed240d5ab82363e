// Counting global allocator for tests: proves that a step allocates nothing.
// Usage: { rotorsim::test::AllocationCounter c; step(); EXPECT_EQ(c.count(), 0); }
#pragma once

#include <cstddef>

namespace rotorsim::test {

// Number of calls to operator new (any form) on this thread since the process started.
std::size_t allocations_on_this_thread();

// Counts the allocations made on this thread during its lifetime.
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocations_on_this_thread()) {}
  std::size_t count() const { return allocations_on_this_thread() - start_; }

 private:
  std::size_t start_;
};

}  // namespace rotorsim::test
