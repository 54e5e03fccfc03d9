#pragma once

// Counts heap allocations made through the global operator new on this thread's
// behalf. Link allocation_counter.cc into a test or benchmark binary to replace
// operator new; then ScopedAllocationCount measures a region.

#include <cstddef>

namespace rled::testing {

/// Total allocations so far in this process (all threads).
std::size_t AllocationCount();

/// Allocations made between construction and count().
class ScopedAllocationCount {
 public:
  ScopedAllocationCount() : start_(AllocationCount()) {}
  std::size_t count() const { return AllocationCount() - start_; }

 private:
  std::size_t start_;
};

}  // namespace rled::testing
