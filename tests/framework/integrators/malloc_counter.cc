#include "malloc_counter.h"

#include <atomic>
#include <cstddef>

// The one place with process-wide mutable state: malloc has no context argument.
// Atomics, because gtest and the C library may allocate from other threads.
namespace {
std::atomic<long> g_allocations{0};
std::atomic<int> g_counting{0};
}  // namespace

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define RLED_COUNT_ALLOCATIONS 1
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);

// glibc lets an executable interpose these; forwarding to the __libc_ versions
// keeps one heap, so glibc's own free() stays correct.
void* malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed) != 0) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed) != 0) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed) != 0) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
}
#endif

namespace rled::test {

MallocCounter::MallocCounter() {
  g_allocations.store(0);
  g_counting.fetch_add(1);
}
MallocCounter::~MallocCounter() { g_counting.fetch_sub(1); }
long MallocCounter::count() const { return g_allocations.load(); }

bool MallocCounter::available() {
#ifdef RLED_COUNT_ALLOCATIONS
  return true;
#else
  return false;
#endif
}

}  // namespace rled::test
