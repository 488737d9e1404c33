#pragma once
// How close a thread is to the end of its stack: the interpreter and the tracer recurse as deep
// as a scene nests, and stop with a diagnostic before the stack (ulimit -s, or a thread's own)
// ends, instead of crashing.

#include <pthread.h>

#include <cstddef>
#include <cstdint>

namespace povc {

// The lowest address the calling thread's stack may reach, plus `reserve`; 0 if it is not known.
// Looked up once per thread (for the main thread glibc reads /proc/self/maps): a reader may be
// handed on from one thread to another between its runs of input.
inline uintptr_t stack_floor(uintptr_t reserve) {
  thread_local const uintptr_t low = [] {
    pthread_attr_t attr;
    if (pthread_getattr_np(pthread_self(), &attr) != 0) return uintptr_t{0};
    void* bottom = nullptr;
    size_t size = 0;
    const bool known = pthread_attr_getstack(&attr, &bottom, &size) == 0;
    pthread_attr_destroy(&attr);
    return known ? reinterpret_cast<uintptr_t>(bottom) : uintptr_t{0};
  }();
  return low ? low + reserve : 0;
}

// Where this call's frame is on the machine's stack (a sanitizer's fake stack not included).
[[gnu::always_inline]] inline uintptr_t stack_here() {
  return reinterpret_cast<uintptr_t>(__builtin_frame_address(0));
}

}  // namespace povc
