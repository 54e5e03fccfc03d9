#pragma once

// Counts calls to malloc, calloc and realloc (and so operator new) while a
// MallocCounter is alive. tests/support/allocation_counter.h sees only operator
// new; CVODE is C and allocates with malloc, so checking that a CVODE step
// allocates nothing needs this. Works by interposing glibc's malloc in the test
// executable; elsewhere (or under sanitizers, which interpose malloc themselves)
// available() is false and the test skips.

namespace rled::test {

class MallocCounter {
 public:
  MallocCounter();
  ~MallocCounter();
  MallocCounter(const MallocCounter&) = delete;
  MallocCounter& operator=(const MallocCounter&) = delete;

  /// Allocations since construction.
  long count() const;
  static bool available();
};

}  // namespace rled::test
