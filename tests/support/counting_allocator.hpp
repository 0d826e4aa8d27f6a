#pragma once
// Test support: counts heap allocations (the global operator new) and mutex locks
// (pthread_mutex_lock and pthread_mutex_trylock, which std::mutex calls) made on the calling
// thread inside a CountingScope, for code that must make none: an estimator step, the WAM
// driver's 500 Hz tick. It replaces operator new and the two pthread functions for the whole
// test executable, so exactly one source file of an executable includes it.
#include <dlfcn.h>
#include <pthread.h>

#include <cstdlib>
#include <new>

namespace handover::testing {

inline thread_local bool counting = false;
inline thread_local long allocations_counted = 0;
inline thread_local long locks_counted = 0;

// Counts from construction to destruction, on this thread.
class CountingScope {
 public:
  CountingScope() {
    allocations_counted = 0;
    locks_counted = 0;
    counting = true;
  }
  ~CountingScope() { counting = false; }
  CountingScope(const CountingScope&) = delete;
  CountingScope& operator=(const CountingScope&) = delete;
  long allocations() const { return allocations_counted; }
  long locks() const { return locks_counted; }
};

// The next definition of a libc function (the real one).
template <class Function>
Function* next_definition(const char* name) {
  return reinterpret_cast<Function*>(dlsym(RTLD_NEXT, name));
}

}  // namespace handover::testing

void* operator new(std::size_t size) {
  if (handover::testing::counting) ++handover::testing::allocations_counted;
  if (void* memory = std::malloc(size ? size : 1)) return memory;
  throw std::bad_alloc();
}
// Not inlined: GCC 12 would otherwise see `free` on memory from `new` at each inlined delete and
// warn (-Wmismatched-new-delete), though this pair is what replaces both.
[[gnu::noinline]] void operator delete(void* memory) noexcept { std::free(memory); }
[[gnu::noinline]] void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }

extern "C" int pthread_mutex_lock(pthread_mutex_t* mutex) {
  static auto* const real =
      handover::testing::next_definition<int(pthread_mutex_t*)>("pthread_mutex_lock");
  if (handover::testing::counting) ++handover::testing::locks_counted;
  return real(mutex);
}

extern "C" int pthread_mutex_trylock(pthread_mutex_t* mutex) {
  static auto* const real =
      handover::testing::next_definition<int(pthread_mutex_t*)>("pthread_mutex_trylock");
  if (handover::testing::counting) ++handover::testing::locks_counted;
  return real(mutex);
}
