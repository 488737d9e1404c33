// An allocator for std::vector that leaves new elements unwritten on resize(): the elements are
// written afterwards, each once, by whichever thread makes them. That thread then also takes
// the page faults of a large array, and no serial pass zeroes memory first (on a virtual
// machine a first touch of fresh memory can cost more than what is computed for it).
#pragma once

#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace povc::trace {

template <class T>
struct UninitialisedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  using std::allocator<T>::allocator;

  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    if constexpr (sizeof...(Args) != 0) {
      ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    } else if constexpr (!(std::is_trivially_copyable_v<U> && std::is_trivially_destructible_v<U>)) {
      ::new (static_cast<void*>(p)) U;
    }
    // Else nothing at all, not even a default constructor: U is an implicit-lifetime type, so
    // the allocated storage already holds the element, to be assigned before it is read.
  }
};

}  // namespace povc::trace
