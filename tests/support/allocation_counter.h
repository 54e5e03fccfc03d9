#pragma once

// Counts heap allocations in a test or benchmark binary: link allocation_counter.cc
// into it. It replaces the global operator new (all forms, aligned ones included)
// and, with glibc, interposes malloc, calloc and realloc, so that C allocations
// (CVODE's, and Eigen's, which uses malloc directly) are seen as well as C++ ones.
// Each allocation is counted once: operator new allocates through the counted malloc.
//
// Under AddressSanitizer (or ThreadSanitizer) the sanitizer owns malloc, and an
// interposed malloc would hand it memory it did not allocate; there only operator
// new is counted, and CountsMalloc() is false. A test that must see C allocations
// skips then:
//
//   if (!rled::testing::CountsMalloc()) GTEST_SKIP() << rled::testing::kMallocCountUnavailable;
//   rled::testing::ScopedAllocationCount allocations;
//   ...
//   EXPECT_EQ(allocations.count(), 0u);

#include <cstddef>

namespace rled::testing {

/// Allocations so far in this process (all threads): operator new, plus malloc,
/// calloc and realloc when CountsMalloc().
std::size_t AllocationCount();

/// Whether malloc, calloc and realloc are counted (glibc, no sanitizer); operator
/// new always is.
bool CountsMalloc();

/// Why CountsMalloc() is false, for GTEST_SKIP().
inline constexpr const char* kMallocCountUnavailable =
    "malloc/calloc/realloc are not counted in this build (a sanitizer intercepts malloc, or not glibc); "
    "only operator new is";

/// Allocations made between construction and count().
class ScopedAllocationCount {
 public:
  ScopedAllocationCount() : start_(AllocationCount()) {}
  std::size_t count() const { return AllocationCount() - start_; }

 private:
  std::size_t start_;
};

}  // namespace rled::testing
